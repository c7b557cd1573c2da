#pragma once
/// One-dimensional Coulomb friction with either a smooth (regularised) sign or a stick–slip state
/// machine (THEORY-NOTES §6 [2.200–2.201]). Used by the friction element and the keel guide.
///
/// smooth:     f = −μ_d N s(v),  s(v) = v / √(v² + ε²)  (ε = width [m/s]: |s| ≥ 0.99 for |v| ≥ 7ε)
/// stick–slip: stuck:    f = −k_s (x − x_s) − c_s v   (stiff spring to the anchor x_s, "rigid connection")
///             slipping: f = −μ_d N σ                  (σ = ±1, the slip direction, fixed within a step)
/// The first commit anchors the stuck element where it is. Switching happens only in commit(): slipping → stuck when v σ ≤ 0 (the relative velocity reached
/// zero), anchor x_s = x; stuck → slipping when |k_s (x − x_s)| > μ_s N, σ = sign(x − x_s).
#include <cmath>
#include <span>
#include <string>
#include <vector>

#include "coral/core/error.hpp"

namespace coral::connect {

struct FrictionLaw {
  enum class Mode { kSmooth, kStickSlip };
  Mode mode = Mode::kSmooth;
  double mu_dynamic = 0.0;      ///< μ_d [-]
  double mu_static = 0.0;       ///< μ_s [-] (stick–slip; ≥ μ_d)
  double width = 1e-3;          ///< ε [m/s] (smooth)
  double stick_stiffness = 1e9; ///< k_s [N/m] (stick–slip)
  double stick_damping = 0.0;   ///< c_s [N s/m] (stick–slip)
};

/// Starts stuck; the first commit (the initial state, e.g. the static equilibrium) sets the anchor.
struct FrictionState {
  bool initialised = false;
  bool stuck = true;
  double anchor = 0.0;     ///< x_s [m]
  double direction = 0.0;  ///< σ
};

/// Checkpoint of a FrictionState: 4 values appended / read (checkpoint blocks of the connectors).
inline void put_friction_state(std::vector<double>& out, const FrictionState& s) {
  out.insert(out.end(), {s.initialised ? 1.0 : 0.0, s.stuck ? 1.0 : 0.0, s.anchor, s.direction});
}
inline FrictionState get_friction_state(const double* in) {
  FrictionState s;
  s.initialised = in[0] != 0.0;
  s.stuck = in[1] != 0.0;
  s.anchor = in[2];
  s.direction = in[3];
  return s;
}

/// Reads n values of a connector's checkpoint block (ConfigError naming the connector when short).
inline const double* take_state(std::span<const double>& in, size_t n, const std::string& who) {
  if (in.size() < n) throw ConfigError("checkpoint: the state of connector '" + who + "' is missing or truncated");
  const double* p = in.data();
  in = in.subspan(n);
  return p;
}

/// Friction force f [N] on B along the axis and its partial derivatives.
struct FrictionForce {
  double f = 0.0, dfdx = 0.0, dfdv = 0.0, dfdN = 0.0;
};

inline FrictionForce friction_force(const FrictionLaw& law, const FrictionState& st, double x, double v, double N) {
  FrictionForce r;
  if (law.mode == FrictionLaw::Mode::kSmooth) {
    const double e = law.width;
    const double q = std::sqrt(v * v + e * e);
    const double s = v / q;
    r.f = -law.mu_dynamic * N * s;
    r.dfdv = -law.mu_dynamic * N * e * e / (q * q * q);
    r.dfdN = -law.mu_dynamic * s;
  } else if (st.stuck) {
    r.f = -law.stick_stiffness * (x - st.anchor) - law.stick_damping * v;
    r.dfdx = -law.stick_stiffness;
    r.dfdv = -law.stick_damping;
  } else {
    r.f = -law.mu_dynamic * N * st.direction;
    r.dfdN = -law.mu_dynamic * st.direction;
  }
  return r;
}

/// Regime switching at a converged step; returns true when the regime changed.
inline bool friction_commit(const FrictionLaw& law, FrictionState& st, double x, double v, double N) {
  if (law.mode != FrictionLaw::Mode::kStickSlip) return false;
  if (!st.initialised) {
    st.initialised = true;
    st.stuck = true;
    st.anchor = x;
    return false;
  }
  if (st.stuck) {
    const double spring = law.stick_stiffness * (x - st.anchor);
    if (std::abs(spring) > law.mu_static * N) {
      st.stuck = false;
      st.direction = spring > 0.0 ? 1.0 : -1.0;
      return true;
    }
    return false;
  }
  if (v * st.direction <= 0.0) {
    st.stuck = true;
    st.anchor = x;
    return true;
  }
  return false;
}

}  // namespace coral::connect
