#pragma once
// Test-side integrator (the coupled simulator of lib/coral/sim is not used here): point masses with
// three translational DOFs each, connectors between masses or the ground (index −1), linear springs
// to the ground and constant forces. Newmark average acceleration (β = 1/4, γ = 1/2, energy
// conserving for linear systems) with Newton iterations on the connectors' tangents; commit() is
// called on every connector at the initial state and after every converged step (no re-solve on a
// regime change).
#include <cmath>
#include <stdexcept>
#include <string>
#include <vector>

#include "coral/connect/connector.hpp"

namespace coral::connect::tu {

struct PointMassSystem {
  struct Link {
    Connector* c;
    int a, b;  // mass indices, −1 = ground at the origin
  };
  std::vector<double> mass;          // [kg]
  std::vector<Vec3> spring;          // diagonal stiffness to the ground [N/m]
  std::vector<Vec3> external;        // constant force [N]
  std::vector<Link> links;
  VecX x, v, a;                      // 3n
  double t = 0.0;
  int newton_max = 50;

  int n() const { return static_cast<int>(mass.size()); }
  void init(const VecX& x0, const VecX& v0) {
    x = x0;
    v = v0;
    spring.resize(mass.size(), Vec3::Zero());
    external.resize(mass.size(), Vec3::Zero());
    commit();
    VecX f;
    MatX K, C;
    forces(x, v, t, f, K, C);
    a.resize(x.size());
    for (int i = 0; i < 3 * n(); ++i) a[i] = f[i] / mass[i / 3];
  }
  NodeState node(const VecX& xx, const VecX& vv, int i) const {
    NodeState s;
    if (i >= 0) {
      s.position = xx.segment<3>(3 * i);
      s.velocity = vv.segment<3>(3 * i);
    }
    return s;
  }
  void forces(const VecX& xx, const VecX& vv, double tt, VecX& f, MatX& K, MatX& C) const {
    const int m = 3 * n();
    f.setZero(m);
    K.setZero(m, m);
    C.setZero(m, m);
    for (int i = 0; i < n(); ++i) {
      f.segment<3>(3 * i) = external[i] - spring[i].cwiseProduct(xx.segment<3>(3 * i));
      K.block<3, 3>(3 * i, 3 * i) = spring[i].asDiagonal();
    }
    ConnectorLoad l;
    for (const auto& k : links) {
      k.c->evaluate(tt, node(xx, vv, k.a), node(xx, vv, k.b), l);
      const int idx[2] = {k.a, k.b};
      for (int p = 0; p < 2; ++p) {
        if (idx[p] < 0) continue;
        f.segment<3>(3 * idx[p]) += l.force.segment<3>(6 * p);
        for (int q = 0; q < 2; ++q) {
          if (idx[q] < 0) continue;
          K.block<3, 3>(3 * idx[p], 3 * idx[q]) += l.stiffness.block<3, 3>(6 * p, 6 * q);
          C.block<3, 3>(3 * idx[p], 3 * idx[q]) += l.damping.block<3, 3>(6 * p, 6 * q);
        }
      }
    }
  }
  bool commit() {
    bool changed = false;
    for (const auto& k : links) changed |= k.c->commit(t, node(x, v, k.a), node(x, v, k.b));
    return changed;
  }
  /// One step of size dt; returns the number of Newton iterations.
  int step(double dt) {
    const int m = 3 * n();
    VecX xn = x + dt * v + 0.25 * dt * dt * a;  // predictor: a_{n+1} = a_n
    VecX f, an(m), vn(m);
    MatX K, C;
    VecX Mdiag(m);
    for (int i = 0; i < m; ++i) Mdiag[i] = mass[i / 3];
    const double t1 = t + dt;
    std::string hist;
    auto residual = [&](const VecX& xt, VecX& r) {
      an = 4.0 / (dt * dt) * (xt - x - dt * v) - a;
      vn = v + 0.5 * dt * (a + an);
      forces(xt, vn, t1, f, K, C);
      r = Mdiag.cwiseProduct(an) - f;
    };
    VecX r, rt;
    for (int it = 1; it <= newton_max; ++it) {
      residual(xn, r);
      MatX J = K + (2.0 / dt) * C;
      J.diagonal() += 4.0 / (dt * dt) * Mdiag;
      VecX dx = J.partialPivLu().solve(-r);
      // Backtracking: halve the update while the residual grows (steep regularised friction).
      for (int h = 0; h < 30; ++h) {
        residual(xn + dx, rt);
        if (rt.norm() <= r.norm() || dx.norm() <= 1e-12 * (1.0 + xn.norm())) break;
        dx *= 0.5;
      }
      xn += dx;
      if (it > newton_max - 5) hist += " " + std::to_string(dx.norm()) + "/" + std::to_string(r.norm());
      if (dx.norm() <= 1e-12 * (1.0 + xn.norm())) {
        an = 4.0 / (dt * dt) * (xn - x - dt * v) - a;
        vn = v + 0.5 * dt * (a + an);
        x = xn;
        v = vn;
        a = an;
        t = t1;
        commit();
        return it;
      }
    }
    throw std::runtime_error("point-mass Newmark: Newton did not converge at t = " + std::to_string(t1) + " (|dx|/|r|:" + hist + ")");
  }
};

/// Parabolic refinement of the extremum at sample i of y (uniform spacing): returns the value.
inline double peak_value(const std::vector<double>& y, size_t i) {
  const double y0 = y[i - 1], y1 = y[i], y2 = y[i + 1];
  const double den = y0 - 2.0 * y1 + y2;
  if (den == 0.0) return y1;
  const double s = 0.5 * (y0 - y2) / den;
  return y1 - 0.25 * (y0 - y2) * s;
}

}  // namespace coral::connect::tu
