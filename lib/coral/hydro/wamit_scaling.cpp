#include "coral/hydro/wamit_scaling.hpp"

#include <cmath>

#include "coral/io/wamit_common.hpp"

namespace coral::hydro {

using io::rotation_count;

double added_mass_factor(const WamitScaling& s, size_t i, size_t j) {
  return s.rho * std::pow(s.ulen, 3 + rotation_count(i, j));
}
double damping_factor(const WamitScaling& s, size_t i, size_t j, double omega) {
  return s.rho * omega * std::pow(s.ulen, 3 + rotation_count(i, j));
}
double hydrostatic_factor(const WamitScaling& s, size_t i, size_t j) {
  return s.rho * s.g * std::pow(s.ulen, 2 + rotation_count(i, j));
}
double excitation_factor(const WamitScaling& s, size_t i) { return s.rho * s.g * std::pow(s.ulen, 2 + rotation_count(i)); }
double second_order_factor(const WamitScaling& s, size_t i) {
  return s.rho * s.g * std::pow(s.ulen, 1 + rotation_count(i));
}
double rao_factor(const WamitScaling& s, size_t i) { return 1.0 / std::pow(s.ulen, rotation_count(i)); }

}  // namespace coral::hydro
