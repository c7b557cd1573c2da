#pragma once
// Random node states for the connector tests.
#include <random>

#include "coral/connect/relative_frame.hpp"

namespace coral::connect::tu {

inline NodeState random_node(std::mt19937& g, double pos_scale, double rot_scale, double vel_scale) {
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  NodeState n;
  n.position = pos_scale * Vec3(u(g), u(g), u(g));
  n.rotation = rotation_exp(rot_scale * Vec3(u(g), u(g), u(g)));
  n.velocity = vel_scale * Vec3(u(g), u(g), u(g));
  n.angular_velocity = 0.3 * vel_scale * Vec3(u(g), u(g), u(g));
  return n;
}

}  // namespace coral::connect::tu
