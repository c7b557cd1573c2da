#include "coral/lines/moored_equilibrium.hpp"

#include <Eigen/LU>
#include <algorithm>
#include <cmath>

#include "coral/core/error.hpp"
#include "coral/core/text.hpp"

namespace coral::lines {

Vec6 pose_offset(const BodyPose& rest, const BodyPose& p) {
  Vec6 q;
  q.head<3>() = p.position - rest.position;
  const Eigen::AngleAxisd aa(Mat3(p.rotation * rest.rotation.transpose()));
  q.tail<3>() = aa.angle() * aa.axis();
  return q;
}

namespace {

class BodyNewton {
 public:
  BodyNewton(const std::vector<MooredBodyModel>& b, MooringNetwork& l, const EquilibriumOptions& o)
      : bodies_(b), lines_(l), opt_(o), n_(static_cast<Eigen::Index>(6 * b.size())) {
    max_move_ = 1e300;
    for (size_t i = 0; i < lines_.size(); ++i)
      max_move_ = std::min(max_move_, opt_.move_fraction * lines_.line(i).model.total_length());
    scale_ = VecX(n_);
    for (size_t k = 0; k < bodies_.size(); ++k)
      for (int j = 0; j < 6; ++j)
        scale_[static_cast<Eigen::Index>(6 * k) + j] =
            bodies_[k].force_scale * (j < 3 ? 1.0 : std::max(bodies_[k].length_scale, 1e-9));
  }

  /// G at `poses` under load F (fills mooring state and hydro load).
  VecX residual(const std::vector<BodyPose>& poses, const VecX& F, bool stiffness, NetworkState& ms, VecX& hl) {
    ms = lines_.evaluate(poses, stiffness);
    hl = VecX(n_);
    for (size_t k = 0; k < bodies_.size(); ++k) {
      const auto o = static_cast<Eigen::Index>(6 * k);
      hl.segment<6>(o) = bodies_[k].rest_load - bodies_[k].restoring * pose_offset(bodies_[k].rest, poses[k]);
    }
    return hl + ms.load + F;
  }
  double norm(const VecX& g) const { return (g.array() / scale_.array()).abs().maxCoeff(); }
  double merit(const VecX& g) const { return (g.array() / scale_.array()).matrix().norm(); }

  /// Newton at load F from eq (poses, mooring) -> eq on success.
  bool run(Equilibrium& eq, const VecX& F, std::string& why) {
    VecX hl;
    NetworkState ms;
    std::vector<BodyPose> poses = eq.poses;
    lines_.set_start(eq.mooring);
    VecX g;
    try {
      g = residual(poses, F, true, ms, hl);
    } catch (const Error& e) {
      why = e.what();
      return false;
    }
    double nrm = norm(g);
    for (int it = 0; it < opt_.max_iterations && nrm > opt_.tolerance; ++it) {
      MatX k = ms.stiffness;
      for (size_t b = 0; b < bodies_.size(); ++b) k.block<6, 6>(6 * static_cast<Eigen::Index>(b), 6 * static_cast<Eigen::Index>(b)) += bodies_[b].restoring;
      // Column scaling (translations vs rotations) for a well-conditioned solve.
      const Eigen::FullPivLU<MatX> lu(k);
      if (lu.rank() < n_) {
        why = "the restoring matrix (hydrostatics + mooring) is singular at iteration " + std::to_string(it) +
              "; a degree of freedom has no stiffness";
        return false;
      }
      VecX dq = lu.solve(g);
      double limit = 1.0;
      for (size_t b = 0; b < bodies_.size(); ++b) {
        const auto o = static_cast<Eigen::Index>(6 * b);
        limit = std::min(limit, max_move_ / std::max(dq.segment<3>(o).norm(), 1e-300));
        limit = std::min(limit, opt_.max_turn / std::max(dq.segment<3>(o + 3).norm(), 1e-300));
      }
      dq *= limit;
      const double m0 = merit(g);
      double t = 1.0;
      bool accepted = false;
      for (int ls = 0; ls < 30; ++ls, t *= 0.5) {
        std::vector<BodyPose> pt(poses.size());
        for (size_t b = 0; b < poses.size(); ++b) pt[b] = poses[b].moved(t * dq.segment<6>(6 * static_cast<Eigen::Index>(b)));
        lines_.set_start(ms);  // every trial starts from the accepted line shapes
        NetworkState mt;
        VecX hlt, gt;
        try {
          gt = residual(pt, F, true, mt, hlt);
        } catch (const Error& e) {  // a line fails or cannot reach at this trial pose: shorter step
          why = e.what();
          continue;
        }
        // A line in compression (a spurious FE branch of a chain folded on itself) rejects the trial.
        bool compressed = false;
        for (const NetworkLineState& lp : mt.lines) {
          double f0 = 0.0;
          for (int e = 0; e < 2; ++e) {
            const int b = lines_.line(static_cast<size_t>(&lp - mt.lines.data())).end[e].body;
            if (b >= 0) f0 = std::max(f0, bodies_[static_cast<size_t>(b)].force_scale);
          }
          compressed = compressed || lp.solution.min_tension < -1e-3 * f0;
        }
        if (compressed) {
          why = "a line goes into compression";
          continue;
        }
        const double nt = norm(gt);
        if (merit(gt) < (1.0 - 1e-4 * t) * m0 || nt < opt_.tolerance) {
          poses = std::move(pt);
          ms = std::move(mt);
          hl = hlt;
          g = gt;
          nrm = nt;
          accepted = true;
          break;
        }
      }
      ++eq.iterations;
      if (!accepted) break;
    }
    lines_.set_start(ms);
    if (!(nrm <= opt_.stall_tolerance)) {
      Eigen::Index worst = 0;
      (g.array() / scale_.array()).abs().maxCoeff(&worst);
      why = "Newton stalled at scaled residual " + format_number(nrm, 3) + " (body '" +
            bodies_[static_cast<size_t>(worst / 6)].name + "', DOF " + std::to_string(worst % 6 + 1) + ")" +
            (why.empty() ? "" : "; last trial: " + why);
      return false;
    }
    eq.poses = std::move(poses);
    eq.mooring = std::move(ms);
    eq.hydro_load = hl;
    eq.residual = g;
    eq.external = F;
    return true;
  }

 private:
  const std::vector<MooredBodyModel>& bodies_;
  MooringNetwork& lines_;
  const EquilibriumOptions& opt_;
  Eigen::Index n_;
  double max_move_ = 1e300;
  VecX scale_;
};

}  // namespace

Equilibrium solve_moored_equilibrium(const std::vector<MooredBodyModel>& bodies, MooringNetwork& lines,
                                     const VecX& external, const Equilibrium* start, const EquilibriumOptions& opt) {
  const auto n = static_cast<Eigen::Index>(6 * bodies.size());
  if (external.size() != n || lines.body_count() != static_cast<int>(bodies.size()))
    throw ConfigError("moored equilibrium: " + std::to_string(bodies.size()) + " bodies, " +
                      std::to_string(lines.body_count()) + " in the line network, load of size " +
                      std::to_string(external.size()));
  BodyNewton newton(bodies, lines, opt);
  Equilibrium eq;
  VecX f0 = VecX::Zero(n);
  if (start) {
    eq.poses = start->poses;
    eq.mooring = start->mooring;
    if (start->external.size() == n) f0 = start->external;
  } else {
    for (const MooredBodyModel& b : bodies) eq.poses.push_back(b.rest);
  }
  std::string why;
  Equilibrium trial = eq;
  if (newton.run(trial, external, why)) {
    trial.load_stages = 1;
    eq = std::move(trial);
  } else {
    // Load continuation from f0 to the full load: the equilibrium at f0 first (from rest it may
    // itself need stepping only when f0 != 0, which it is not from rest).
    int iterations = trial.iterations;
    trial = eq;
    if (!newton.run(trial, f0, why))
      throw NumericalError("moored equilibrium without the external load: " + why);
    iterations += trial.iterations;
    eq = trial;
    double alpha = 0.0, d = 0.25;
    int stages = 1;
    while (alpha < 1.0) {
      if (++stages > opt.max_stages || d < 1e-6) {
        throw NumericalError("moored equilibrium: load continuation failed at " + format_number(100 * alpha, 4) +
                             " % of the load change (" + why + "); external load too large for the mooring?");
      }
      const double at = std::min(1.0, alpha + d);
      trial = eq;
      trial.iterations = 0;
      if (newton.run(trial, f0 + at * (external - f0), why)) {
        iterations += trial.iterations;
        eq = std::move(trial);
        alpha = at;
        d *= 1.5;
      } else {
        iterations += trial.iterations;
        d *= 0.5;
      }
    }
    eq.iterations = iterations;
    eq.load_stages = stages;
  }
  eq.offset = VecX(n);
  for (size_t k = 0; k < bodies.size(); ++k)
    eq.offset.segment<6>(6 * static_cast<Eigen::Index>(k)) = pose_offset(bodies[k].rest, eq.poses[k]);
  return eq;
}

}  // namespace coral::lines
