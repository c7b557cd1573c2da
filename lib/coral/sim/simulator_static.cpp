/// Initial static equilibrium of sim::Simulator: bodies, lines (static solves) and connectors.
///
/// Unknowns y = (x_G, Δθ) about the start pose (R = exp(skew(Δθ)) R_start), zero velocity and
/// acceleration. Residual G(y) = Σ generalised loads at the CoG (loads at t0, gravity, lines solved
/// statically with their ends at the body points, connectors). Newton with the tangent −∂G/∂y of
/// Simulator::evaluate (loads' stiffness, condensed line stiffness S = K_cc − K_cf K_ff⁻¹ K_fc,
/// geometric moment terms), step limits and a backtracking line search on the scaled residual.
#include <algorithm>
#include <cmath>

#include "coral/core/error.hpp"
#include "coral/core/text.hpp"
#include "coral/sim/simulator.hpp"
#include "coral/sim/simulator_internal.hpp"

namespace coral::sim {

int Simulator::solve_static(int max_iterations) {
  if (initialised_) throw ConfigError("simulator: solve_static() after initialise()");
  const size_t n = bodies_.size();
  using Idx = Eigen::Index;
  std::vector<double> fscale(n), lscale(n);
  for (size_t i = 0; i < n; ++i) {
    const RigidBody& b = bodies_[i];
    fscale[i] = b.mass * opt_.gravity + 1.0;
    Eigen::SelfAdjointEigenSolver<Mat3> es(b.inertia_cog);
    lscale[i] = std::max({1.0, b.cog.norm(), std::sqrt(es.eigenvalues().maxCoeff() / b.mass)});
    data_[i].xg1 = data_[i].xg;
    data_[i].dth.setZero();
  }
  auto kin = [&]() {
    for (size_t i = 0; i < n; ++i) {
      BodyData& d = data_[i];
      const RigidBody& b = bodies_[i];
      d.R1 = so3_exp(d.dth) * d.R;
      d.Jl = so3_left_jacobian(d.dth);
      d.vg1.setZero(), d.ag1.setZero(), d.w1.setZero(), d.alpha1.setZero();
      BodyState& s = trial_[i];
      s = BodyState{};
      s.rotation = d.R1;
      s.position = d.xg1 - d.R1 * b.cog;
      s.displacement.head<3>() = s.position - b.rest_position;
      s.displacement.tail<3>() = so3_log(d.R1 * b.rest_rotation.transpose());
    }
  };
  auto norm = [&]() {
    double w = 0.0;
    for (size_t i = 0; i < n; ++i) {
      const Vec6& g = data_[i].G1;
      w = std::max({w, g.head<3>().cwiseAbs().maxCoeff() / fscale[i],
                    g.tail<3>().cwiseAbs().maxCoeff() / (fscale[i] * lscale[i])});
    }
    return w;
  };
  constexpr double kTolerance = 1e-10, kMaxMove = 5.0, kMaxTurn = 0.05;
  kin();
  evaluate(true, true);
  double nrm = norm();
  int it = 0;
  for (; it < max_iterations && nrm > kTolerance; ++it) {
    VecX g(6 * static_cast<Idx>(n));
    for (size_t i = 0; i < n; ++i) g.segment<6>(6 * static_cast<Idx>(i)) = data_[i].G1;
    const Eigen::FullPivLU<MatX> lu(tangent_);
    VecX dy = lu.solve(g);
    if (!dy.allFinite()) throw NumericalError("static equilibrium: singular stiffness (a body DOF has no restoring)");
    double lim = 1.0;
    for (size_t i = 0; i < n; ++i) {
      const Idx bi = 6 * static_cast<Idx>(i);
      lim = std::min({lim, kMaxMove / std::max(dy.segment<3>(bi).norm(), 1e-300),
                      kMaxTurn / std::max(dy.segment<3>(bi + 3).norm(), 1e-300)});
    }
    dy *= lim;
    std::vector<Vec3> x0(n), t0(n);
    for (size_t i = 0; i < n; ++i) x0[i] = data_[i].xg1, t0[i] = data_[i].dth;
    double s = 1.0;
    bool accepted = false;
    for (int ls = 0; ls < 30 && !accepted; ++ls, s *= 0.5) {
      for (size_t i = 0; i < n; ++i) {
        data_[i].xg1 = x0[i] + s * dy.segment<3>(6 * static_cast<Idx>(i));
        data_[i].dth = t0[i] + s * dy.segment<3>(6 * static_cast<Idx>(i) + 3);
      }
      kin();
      try {
        evaluate(true, true);
      } catch (const NumericalError&) {
        continue;  // a line does not solve at this trial pose: shorter step
      }
      const double nt = norm();
      if (std::isfinite(nt) && (nt < (1.0 - 1e-4 * s) * nrm || nt <= kTolerance)) {
        nrm = nt;
        accepted = true;
      }
    }
    if (!accepted) {  // restore the last accepted pose and stop
      for (size_t i = 0; i < n; ++i) data_[i].xg1 = x0[i], data_[i].dth = t0[i];
      kin();
      evaluate(true, true);
      nrm = norm();
      break;
    }
  }
  if (!(nrm <= 1e-6))
    throw NumericalError("static equilibrium did not converge: scaled residual " + format_number(nrm, 3) + " after " +
                         std::to_string(it) + " Newton iterations at t = " + format_number(t_, 6) + " s");
  for (size_t i = 0; i < n; ++i) {
    BodyData& d = data_[i];
    d.xg = d.xg1;
    d.R = d.R1;
    d.vg.setZero(), d.w.setZero(), d.ag.setZero(), d.alpha.setZero(), d.h.setZero();
    state_[i] = trial_[i];
  }
  for (const auto& cp : couplings_) cp->commit(true);
  return it;
}

}  // namespace coral::sim
