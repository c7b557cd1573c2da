#include "coral/lines/mooring_system.hpp"

#include <Eigen/SparseLU>
#include <algorithm>
#include <cmath>
#include <string>

#include "coral/core/error.hpp"
#include "coral/core/rotation.hpp"

namespace coral::lines {

BodyPose BodyPose::moved(const Vec6& dq) const {
  BodyPose p;
  p.position = position + dq.head<3>();
  const Vec3 th = dq.tail<3>();
  const double a = th.norm();
  const Mat3 dr = a > 0.0 ? Mat3(Eigen::AngleAxisd(a, th / a).toRotationMatrix()) : Mat3::Identity();
  p.rotation = dr * rotation;
  return p;
}

MatX condensed_ends_stiffness(const LineModel& model, const VecX& y, const std::vector<int>& ends,
                              const StaticOptions& options, const VecX* y_ref) {
  // Same line with the body ends released: their position rows keep the unconstrained residual and tangent.
  LineModel free_model = model;
  for (int e : ends) (e == 0 ? free_model.end_a : free_model.end_b).kind = LineEnd::Kind::kFree;
  StaticSystem sys(free_model, options);
  sys.set_reference(y_ref ? *y_ref : y);
  const int n = model.unknown_count();
  const int m = static_cast<int>(ends.size());
  VecX R(n);
  Eigen::SparseMatrix<double> K = sys.pattern();
  sys.evaluate(y, 1.0, R, &K);
  // c index of unknown i: -1 when i is not a position row of a condensed end.
  std::vector<int> c0;
  for (int e : ends) c0.push_back(LineModel::r_index(e == 0 ? 0 : model.element_count()));
  auto c_of = [&](int i) {
    for (int k = 0; k < m; ++k)
      if (i >= c0[static_cast<size_t>(k)] && i < c0[static_cast<size_t>(k)] + 3) return 3 * k + i - c0[static_cast<size_t>(k)];
    return -1;
  };
  // K_mod = K_ff (+) I_cc; B = K_fc (rows c zero); Z = K_mod⁻¹ B; S = K_cc − K_cf Z.
  Eigen::SparseMatrix<double> Km = K;
  MatX B = MatX::Zero(n, 3 * m), kcc = MatX::Zero(3 * m, 3 * m), kcf = MatX::Zero(3 * m, n);
  for (int col = 0; col < Km.outerSize(); ++col)
    for (int p = Km.outerIndexPtr()[col]; p < Km.outerIndexPtr()[col + 1]; ++p) {
      const int row = Km.innerIndexPtr()[p];
      double& v = Km.valuePtr()[p];
      const int rc = c_of(row), cc = c_of(col);
      if (rc >= 0 && cc >= 0) kcc(rc, cc) = v;
      else if (rc >= 0) kcf(rc, col) = v;
      else if (cc >= 0) B(row, cc) = v;
      if (rc >= 0 || cc >= 0) v = row == col ? 1.0 : 0.0;
    }
  Eigen::SparseLU<Eigen::SparseMatrix<double>, Eigen::COLAMDOrdering<int>> lu;
  lu.compute(Km);
  if (lu.info() != Eigen::Success)
    throw NumericalError("line '" + model.name + "': singular tangent in the condensation of the body ends");
  const MatX Z = lu.solve(B);
  return kcc - kcf * Z;
}

Mat3 condensed_end_stiffness(const LineModel& model, const VecX& y, int end, const StaticOptions& options,
                             const VecX* y_ref) {
  return condensed_ends_stiffness(model, y, {end}, options, y_ref);
}

namespace {

/// y with its nodes moved by the end displacements to p[0], p[1], weighted linearly along the line.
VecX moved_shape(const LineModel& m, const VecX& y, const Vec3 p[2]) {
  VecX out = y;
  const Vec3 d0 = p[0] - y.segment<3>(LineModel::r_index(0));
  const Vec3 d1 = p[1] - y.segment<3>(LineModel::r_index(m.element_count()));
  const double L = m.total_length();
  for (int k = 0; k < m.node_count(); ++k) {
    const double w = m.node_s(k) / L;
    out.segment<3>(LineModel::r_index(k)) += (1.0 - w) * d0 + w * d1;
  }
  return out;
}

void set_ends(LineModel& m, const Vec3 p[2]) {
  m.end_a.position = p[0];
  m.end_b.position = p[1];
}

}  // namespace

MooringNetwork::MooringNetwork(std::vector<NetworkLine> lines, int bodies, StaticOptions options)
    : lines_(std::move(lines)), bodies_(bodies), opt_(options), last_(lines_.size()) {
  for (const NetworkLine& l : lines_)
    for (int e = 0; e < 2; ++e) {
      if (!l.end[e].on_body()) continue;
      if (l.end[e].body >= bodies_)
        throw ConfigError("line '" + l.model.name + "': end on body " + std::to_string(l.end[e].body) + " of " +
                          std::to_string(bodies_));
      if ((e == 0 ? l.model.end_a : l.model.end_b).kind != LineEnd::Kind::kPinned)
        throw ConfigError("line '" + l.model.name + "': moored-body statics needs pinned body ends (no clamped tangent)");
    }
}

Vec3 MooringNetwork::end_position(size_t i, int e, const std::vector<BodyPose>& poses) const {
  const NetworkLine& nl = lines_[i];
  if (!nl.end[e].on_body()) return (e == 0 ? nl.model.end_a : nl.model.end_b).position;
  const BodyPose& p = poses[static_cast<size_t>(nl.end[e].body)];
  return p.position + p.rotation * nl.end[e].point;
}

NetworkLineState MooringNetwork::solve_line(size_t i, const std::vector<BodyPose>& poses, bool stiffness) {
  const NetworkLine& nl = lines_[i];
  LineModel m = nl.model;
  NetworkLineState out;
  for (int e = 0; e < 2; ++e) out.position[e] = end_position(i, e, poses);
  set_ends(m, out.position);
  VecX start;
  bool solved = false;
  std::string why;
  // Trial solves are bounded (a failing start must fail fast: each failure of the full options costs
  // up to several hundred Newton iterations); a converged shape in compression is a folded FE branch.
  StaticOptions trial = opt_;
  trial.max_iterations = std::min(opt_.max_iterations, 30);
  trial.max_load_steps = std::min(opt_.max_load_steps, 12);
  double f_scale = 1.0;
  for (const LineElement& el : m.elements())
    f_scale += el.length * std::abs(m.types[static_cast<size_t>(el.type)].wet_weight(m.environment.water_density,
                                                                                     m.environment.gravity));
  auto attempt = [&](const LineModel& model, const VecX& y0, StaticSolution& s) {
    try {
      s = solve_statics(model, trial, &y0);
      if (s.min_tension < -0.05 * f_scale) {
        why = "line '" + model.name + "': the solution found is in compression (a folded FE branch)";
        return false;
      }
      return true;
    } catch (const NumericalError& e) {
      why = e.what();
      return false;
    }
  };
  const bool have_last = last_[i].size() == m.unknown_count();
  if (have_last) {
    start = moved_shape(m, last_[i], out.position);
    solved = attempt(m, start, out.solution);
  }
  if (!solved) {
    // Elastic catenary between the ends (check_reachable throws InputError for a line too short).
    start = catenary_start(m, opt_.stretch);
    StaticSystem(m, opt_).apply_constraints(start);
    solved = attempt(m, start, out.solution);
    out.restarts = 1;
  }
  if (!solved && have_last) {
    // Continuation of the end positions from the last converged shape (taut lines: a large end move
    // changes the tension by far more than Newton's basin allows in one step).
    const Vec3 from[2] = {last_[i].segment<3>(LineModel::r_index(0)),
                          last_[i].segment<3>(LineModel::r_index(m.element_count()))};
    LineModel mk = m;
    for (int n = 2; n <= 8 && !solved; n *= 2) {
      ++out.restarts;
      VecX y = last_[i];
      bool ok = true;
      for (int k = 1; k <= n && ok; ++k) {
        const double f = static_cast<double>(k) / n;
        const Vec3 p[2] = {from[0] + f * (out.position[0] - from[0]), from[1] + f * (out.position[1] - from[1])};
        set_ends(mk, p);
        const VecX y0 = moved_shape(mk, y, p);
        StaticSolution s;
        ok = attempt(mk, y0, s);
        if (ok) {
          y = s.y;
          if (k == n) {
            out.solution = std::move(s);
            start = y0;
          }
        }
      }
      solved = ok;
    }
  }
  if (!solved) {
    // Diagnose the usual cause: a line with its lower end on the seabed whose horizontal span is below
    // L − h has zero horizontal tension and excess length lying on the seabed (non-unique laid shape).
    const Vec3& pa = out.position[0];
    const Vec3& pb = out.position[1];
    const double span = std::hypot(pb.x() - pa.x(), pb.y() - pa.y()), h = std::abs(pb.z() - pa.z());
    std::string hint;
    if (m.seabed.enabled && span < m.total_length() - h)
      hint = "; the line is slack beyond its laid limit (horizontal span " + std::to_string(span) + " m < length − height " +
             std::to_string(m.total_length() - h) + " m: zero horizontal tension, excess length piled on the seabed)";
    throw NumericalError(why + " (after warm, catenary and end-continuation starts" + hint + ")");
  }
  last_[i] = out.solution.y;
  out.force[0] = out.solution.end_a.force;
  out.force[1] = out.solution.end_b.force;
  for (int e = 0; e < 2; ++e)
    if (nl.end[e].on_body()) out.body_ends.push_back(e);
  if (stiffness && !out.body_ends.empty())
    out.end_stiffness = condensed_ends_stiffness(m, out.solution.y, out.body_ends, opt_, &start);
  return out;
}

NetworkState MooringNetwork::evaluate(const std::vector<BodyPose>& poses, bool stiffness) {
  if (static_cast<int>(poses.size()) != bodies_)
    throw ConfigError("mooring network of " + std::to_string(bodies_) + " bodies evaluated with " +
                      std::to_string(poses.size()) + " poses");
  NetworkState st;
  const Eigen::Index n = 6 * bodies_;
  st.load = VecX::Zero(n);
  if (stiffness) st.stiffness = MatX::Zero(n, n);
  for (size_t i = 0; i < lines_.size(); ++i) {
    NetworkLineState lp = solve_line(i, poses, stiffness);
    const NetworkLine& nl = lines_[i];
    std::vector<Vec3> r;
    for (int e : lp.body_ends) {
      const int b = nl.end[e].body;
      r.push_back(lp.position[e] - poses[static_cast<size_t>(b)].position);
      st.load.segment<3>(6 * b) += lp.force[e];
      st.load.segment<3>(6 * b + 3) += r.back().cross(lp.force[e]);
    }
    if (stiffness)
      for (size_t ci = 0; ci < lp.body_ends.size(); ++ci) {
        const int ei = lp.body_ends[ci], bi = nl.end[ei].body;
        const Eigen::Matrix<double, 3, 6> Ji = point_jacobian(r[ci]);
        for (size_t cj = 0; cj < lp.body_ends.size(); ++cj) {
          const int bj = nl.end[lp.body_ends[cj]].body;
          const Eigen::Matrix<double, 3, 6> Jj = point_jacobian(r[cj]);
          const Mat3 s = lp.end_stiffness.block<3, 3>(3 * static_cast<Eigen::Index>(ci), 3 * static_cast<Eigen::Index>(cj));
          st.stiffness.block<6, 6>(6 * bi, 6 * bj) += Ji.transpose() * s * Jj;
        }
        st.stiffness.block<3, 3>(6 * bi + 3, 6 * bi + 3) -= skew(lp.force[ei]) * skew(r[ci]);
      }
    st.lines.push_back(std::move(lp));
  }
  return st;
}

void MooringNetwork::set_start(const NetworkState& state) {
  if (state.lines.size() != lines_.size()) return;
  for (size_t i = 0; i < lines_.size(); ++i) last_[i] = state.lines[i].solution.y;
}

MatX MooringNetwork::finite_difference_stiffness(const std::vector<BodyPose>& poses, double h_x, double h_theta) {
  const Eigen::Index n = 6 * bodies_;
  MatX k = MatX::Zero(n, n);
  const std::vector<VecX> saved = last_;
  for (Eigen::Index j = 0; j < n; ++j) {
    const double h = j % 6 < 3 ? h_x : h_theta;
    Vec6 dq = Vec6::Zero();
    dq[j % 6] = h;
    std::vector<BodyPose> pp = poses, pm = poses;
    pp[static_cast<size_t>(j / 6)] = poses[static_cast<size_t>(j / 6)].moved(dq);
    pm[static_cast<size_t>(j / 6)] = poses[static_cast<size_t>(j / 6)].moved(-dq);
    last_ = saved;
    const VecX lp = evaluate(pp, false).load;
    last_ = saved;
    const VecX lm = evaluate(pm, false).load;
    k.col(j) = -(lp - lm) / (2.0 * h);
  }
  last_ = saved;
  return k;
}

// ---- one body ----

std::vector<NetworkLine> MooringSystem::to_network(const std::vector<BodyLine>& lines) {
  std::vector<NetworkLine> out;
  for (const BodyLine& l : lines) {
    NetworkLine nl;
    nl.model = l.model;
    nl.end[l.body_end == 0 ? 0 : 1] = {0, l.point};
    out.push_back(std::move(nl));
  }
  return out;
}

MooringSystem::MooringSystem(std::vector<BodyLine> lines, StaticOptions options)
    : lines_(std::move(lines)), net_(to_network(lines_), 1, options) {}

MooringState MooringSystem::evaluate(const BodyPose& pose, bool stiffness) {
  NetworkState ns = net_.evaluate({pose}, stiffness);
  MooringState st;
  st.load = ns.load;
  if (stiffness) st.stiffness = ns.stiffness;
  for (size_t i = 0; i < ns.lines.size(); ++i) {
    NetworkLineState& l = ns.lines[i];
    const int e = lines_[i].body_end == 0 ? 0 : 1;
    LineAtPose lp;
    lp.solution = std::move(l.solution);
    lp.attachment = l.position[e];
    lp.force = l.force[e];
    if (stiffness) lp.end_stiffness = l.end_stiffness;
    st.lines.push_back(std::move(lp));
  }
  return st;
}

void MooringSystem::set_start(const MooringState& state) {
  if (state.lines.size() != lines_.size()) return;
  NetworkState ns;
  for (const LineAtPose& l : state.lines) {
    NetworkLineState s;
    s.solution.y = l.solution.y;
    ns.lines.push_back(std::move(s));
  }
  net_.set_start(ns);
}

Mat6 MooringSystem::finite_difference_stiffness(const BodyPose& pose, double h_x, double h_theta) {
  return net_.finite_difference_stiffness({pose}, h_x, h_theta);
}

}  // namespace coral::lines
