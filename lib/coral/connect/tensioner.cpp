#include "coral/connect/tensioner.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>

#include "coral/connect/contact_spring.hpp"
#include "coral/connect/friction_law.hpp"
#include "coral/core/error.hpp"

namespace coral::connect {

Tensioner::Tensioner(std::string name, const TensionerParams& p, const Vec3& axis) : name_(std::move(name)), p_(p) {
  frame_.Rs = frame_from_axis(axis);
  if (p_.linear_stiffness <= 0.0 && p_.accumulator_length > 0.0)
    p_.linear_stiffness = p_.gas_exponent * p_.nominal_tension / p_.accumulator_length;
}

Tensioner::Axial Tensioner::axial(double t, double z, double zdot) const {
  Axial a;
  if (p_.model == TensionerParams::Model::kLinear) {
    a.tension = p_.nominal_tension - p_.linear_stiffness * z - p_.linear_damping * zdot;
    a.total = a.tension;
    a.dz = -p_.linear_stiffness;
    a.dzdot = -p_.linear_damping;
    return a;
  }
  const double base = 1.0 + z / p_.accumulator_length;
  if (!(base > 0.05)) {
    std::ostringstream m;
    m << "tensioner '" << name_ << "': stroke " << z << " m at t = " << t << " s compresses the accumulator beyond "
      << "95 % of its length z0 = " << p_.accumulator_length << " m (gas law undefined)";
    throw NumericalError(m.str());
  }
  const double T = p_.nominal_tension * std::pow(base, -p_.gas_exponent);
  const double dT = -p_.gas_exponent * T / (base * p_.accumulator_length);
  a.tension = T;
  a.dz = dT;
  if (p_.friction > 0.0) {
    if (p_.friction_width > 0.0) {
      const double e = p_.friction_width;
      const double q = std::sqrt(zdot * zdot + e * e);
      const double s = zdot / q;
      a.friction = -p_.friction * T * s;
      a.dz += -p_.friction * s * dT;
      a.dzdot = -p_.friction * T * e * e / (q * q * q);
    } else {
      a.friction = -p_.friction * T * sigma_;
      a.dz += -p_.friction * sigma_ * dT;
    }
  }
  const double k = p_.stopper_stiffness;
  const bool cubic = p_.stopper == TensionerParams::Stopper::kCubic;
  if (z > p_.stroke_up) {
    const double e = z - p_.stroke_up;
    a.stopper = cubic ? -k * e * e * e : -k * e;
    a.dz += cubic ? -3.0 * k * e * e : -k;
  } else if (z < p_.stroke_down) {
    const double e = p_.stroke_down - z;
    a.stopper = cubic ? k * e * e * e : k * e;
    a.dz += cubic ? -3.0 * k * e * e : -k;
  }
  a.total = a.tension + a.friction + a.stopper;
  return a;
}

void Tensioner::evaluate(double t, const NodeState& a, const NodeState& b, ConnectorLoad& load) const {
  const RelativeState s = frame_.state(a, b);
  const Axial ax = axial(t, s.u.z() + p_.initial_stroke, s.udot.z());
  Vec6 g = Vec6::Zero();
  Mat6 K = Mat6::Zero(), C = Mat6::Zero();
  g.head<2>() = -p_.lateral_stiffness * s.u.head<2>() - p_.lateral_damping * s.udot.head<2>();
  g[2] = ax.total;
  K(0, 0) = K(1, 1) = p_.lateral_stiffness;
  C(0, 0) = C(1, 1) = p_.lateral_damping;
  K(2, 2) = -ax.dz;
  C(2, 2) = -ax.dzdot;
  frame_.assemble(s, g, K, C, load);
  load.force[8] -= p_.tree_weight;  // external load on the riser top, inertial −z
}

bool Tensioner::commit(double t, const NodeState& a, const NodeState& b) {
  const RelativeState s = frame_.state(a, b);
  const double z = s.u.z() + p_.initial_stroke, zd = s.udot.z();
  const Axial ax = axial(t, z, zd);
  const double sigma_old = sigma_;
  sigma_ = zd > 0.0 ? 1.0 : (zd < 0.0 ? -1.0 : 0.0);
  const double total = ax.total;
  last_[0] = z;
  last_[1] = zd;
  last_[2] = total;
  last_[3] = total / p_.count;
  last_[4] = total - p_.tree_weight;
  last_[5] = ax.friction;
  last_[6] = ax.stopper;
  last_[7] = ax.stopper != 0.0 ? 1.0 : 0.0;
  return p_.friction > 0.0 && p_.friction_width <= 0.0 && sigma_ != sigma_old;
}

void Tensioner::save_state(std::vector<double>& out) const {
  out.push_back(sigma_);
  out.insert(out.end(), last_, last_ + 8);
}

void Tensioner::restore_state(std::span<const double>& in) {
  const double* p = take_state(in, 9, name_);
  sigma_ = p[0];
  std::copy(p + 1, p + 9, last_);
}

std::vector<ConnectorChannel> Tensioner::channels() const {
  return {{name_ + ".stroke", "m"},        {name_ + ".stroke_velocity", "m/s"}, {name_ + ".tension", "N"},
          {name_ + ".unit_tension", "N"},  {name_ + ".riser_tension", "N"},     {name_ + ".friction", "N"},
          {name_ + ".stopper_force", "N"}, {name_ + ".on_stopper", "-"}};
}

void Tensioner::channel_values(double* out) const { std::copy(last_, last_ + 8, out); }

}  // namespace coral::connect
