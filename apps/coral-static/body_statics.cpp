#include "body_statics.hpp"

#include "coral/core/rotation.hpp"

namespace coral::app {

lines::Equilibrium solve_moored(MooredModel& m, const VecX& external, const lines::Equilibrium* start) {
  return lines::solve_moored_equilibrium(m.models, *m.network, external, start);
}

Vec3 rotation_deg(const lines::BodyPose& rest, const lines::BodyPose& pose) {
  return euler_from_rotation(pose.rotation * rest.rotation.transpose()) * kRadToDeg;
}

int end_on_body(const MooredModel& m, size_t line, int slot) {
  const lines::NetworkLine& l = m.network->line(line);
  for (int e = 0; e < 2; ++e)
    if (l.end[e].body == slot) return e;
  return -1;
}

}  // namespace coral::app
