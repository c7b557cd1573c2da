#include "coral/lines/mooring_system.hpp"

#include <Eigen/SparseLU>
#include <cmath>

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

Mat3 condensed_end_stiffness(const LineModel& model, const VecX& y, int end, const StaticOptions& options,
                             const VecX* y_ref) {
  // Same line with the body end released: its position rows keep the unconstrained residual and tangent.
  LineModel free_model = model;
  (end == 0 ? free_model.end_a : free_model.end_b).kind = LineEnd::Kind::kFree;
  StaticSystem sys(free_model, options);
  sys.set_reference(y_ref ? *y_ref : y);
  const int n = model.unknown_count();
  VecX R(n);
  Eigen::SparseMatrix<double> K = sys.pattern();
  sys.evaluate(y, 1.0, R, &K);
  const int c0 = LineModel::r_index(end == 0 ? 0 : model.element_count());
  auto is_c = [&](int i) { return i >= c0 && i < c0 + 3; };
  // K_mod = K_ff (+) I_cc; B = K_fc (rows c zero); Z = K_mod⁻¹ B; S = K_cc − K_cf Z.
  Eigen::SparseMatrix<double> Km = K;
  Eigen::MatrixXd B = Eigen::MatrixXd::Zero(n, 3);
  Mat3 kcc = Mat3::Zero();
  Eigen::Matrix<double, 3, Eigen::Dynamic> kcf = Eigen::Matrix<double, 3, Eigen::Dynamic>::Zero(3, n);
  for (int col = 0; col < Km.outerSize(); ++col)
    for (int p = Km.outerIndexPtr()[col]; p < Km.outerIndexPtr()[col + 1]; ++p) {
      const int row = Km.innerIndexPtr()[p];
      double& v = Km.valuePtr()[p];
      const bool rc = is_c(row), cc = is_c(col);
      if (rc && cc) kcc(row - c0, col - c0) = v;
      else if (rc) kcf(row - c0, col) = v;
      else if (cc) B(row, col - c0) = v;
      if (rc || cc) v = row == col ? 1.0 : 0.0;
    }
  Eigen::SparseLU<Eigen::SparseMatrix<double>, Eigen::COLAMDOrdering<int>> lu;
  lu.compute(Km);
  if (lu.info() != Eigen::Success)
    throw NumericalError("line '" + model.name + "': singular tangent in the condensation of the body end");
  const Eigen::MatrixXd Z = lu.solve(B);
  return kcc - kcf * Z;
}

MooringSystem::MooringSystem(std::vector<BodyLine> lines, StaticOptions options)
    : lines_(std::move(lines)), opt_(options), last_(lines_.size()) {
  for (const BodyLine& l : lines_) {
    const LineEnd& e = l.body_end == 0 ? l.model.end_a : l.model.end_b;
    if (e.kind != LineEnd::Kind::kPinned)
      throw ConfigError("line '" + l.model.name + "': moored-body statics needs a pinned body end (no clamped tangent)");
  }
}

LineAtPose MooringSystem::solve_line(size_t i, const BodyPose& pose, bool stiffness) {
  const BodyLine& bl = lines_[i];
  LineModel m = bl.model;
  LineEnd& end = bl.body_end == 0 ? m.end_a : m.end_b;
  const Vec3 r = pose.rotation * bl.point;
  end.position = pose.position + r;
  const int end_node = bl.body_end == 0 ? 0 : m.element_count();
  LineAtPose out;
  out.attachment = end.position;
  VecX start;
  bool solved = false;
  if (last_[i].size() == m.unknown_count()) {
    // Previous shape, moved by the end's displacement weighted linearly along the line.
    start = last_[i];
    const Vec3 d = end.position - start.segment<3>(LineModel::r_index(end_node));
    const double L = m.total_length();
    for (int k = 0; k < m.node_count(); ++k) {
      const double w = bl.body_end == 0 ? 1.0 - m.node_s(k) / L : m.node_s(k) / L;
      start.segment<3>(LineModel::r_index(k)) += w * d;
    }
    try {
      out.solution = solve_statics(m, opt_, &start);
      solved = true;
    } catch (const NumericalError&) {
      solved = false;
    }
  }
  if (!solved) {
    start = catenary_start(m, opt_.stretch);
    StaticSystem(m, opt_).apply_constraints(start);
    out.solution = solve_statics(m, opt_, &start);
  }
  last_[i] = out.solution.y;
  out.force = (bl.body_end == 0 ? out.solution.end_a : out.solution.end_b).force;
  if (stiffness) out.end_stiffness = condensed_end_stiffness(m, out.solution.y, bl.body_end, opt_, &start);
  return out;
}

MooringState MooringSystem::evaluate(const BodyPose& pose, bool stiffness) {
  MooringState st;
  for (size_t i = 0; i < lines_.size(); ++i) {
    LineAtPose lp = solve_line(i, pose, stiffness);
    const Vec3 r = lp.attachment - pose.position;
    st.load.head<3>() += lp.force;
    st.load.tail<3>() += r.cross(lp.force);
    if (stiffness) {
      const Eigen::Matrix<double, 3, 6> J = point_jacobian(r);
      st.stiffness += J.transpose() * lp.end_stiffness * J;
      st.stiffness.bottomRightCorner<3, 3>() -= skew(lp.force) * skew(r);
    }
    st.lines.push_back(std::move(lp));
  }
  return st;
}

void MooringSystem::set_start(const MooringState& state) {
  if (state.lines.size() != lines_.size()) return;
  for (size_t i = 0; i < lines_.size(); ++i) last_[i] = state.lines[i].solution.y;
}

Mat6 MooringSystem::finite_difference_stiffness(const BodyPose& pose, double h_x, double h_theta) {
  Mat6 k = Mat6::Zero();
  const std::vector<VecX> saved = last_;
  for (int j = 0; j < 6; ++j) {
    const double h = j < 3 ? h_x : h_theta;
    Vec6 dq = Vec6::Zero();
    dq[j] = h;
    last_ = saved;
    const Vec6 lp = evaluate(pose.moved(dq), false).load;
    last_ = saved;
    const Vec6 lm = evaluate(pose.moved(-dq), false).load;
    k.col(j) = -(lp - lm) / (2.0 * h);
  }
  last_ = saved;
  return k;
}

}  // namespace coral::lines
