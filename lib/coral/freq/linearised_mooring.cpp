#include "coral/freq/linearised_mooring.hpp"

#include <algorithm>
#include <cmath>

namespace coral::freq {

std::vector<lines::MooredBodyModel> moored_body_models(const FrequencySystem& sys, const std::vector<int>& bodies,
                                                       const lines::MooringNetwork& network) {
  const double rho = sys.water().rho, g = sys.water().g;
  std::vector<lines::MooredBodyModel> out;
  for (size_t slot = 0; slot < bodies.size(); ++slot) {
    const auto k = static_cast<size_t>(bodies[slot]);
    const BodyModel& bm = sys.bodies()[k];
    lines::MooredBodyModel b;
    b.name = bm.name;
    b.rest.position = bm.position;
    b.rest.rotation = bm.rotation;
    const auto o = static_cast<Eigen::Index>(6 * k);
    b.restoring = sys.stiffness().block<6, 6>(o, o);
    const double mass = bm.mass(0, 0);
    const Vec3 weight(0.0, 0.0, -mass * g);
    b.rest_load.head<3>() = weight;
    b.rest_load.tail<3>() = bm.cog.cross(weight);
    double volume = 0.0;
    if (bm.members) {
      const hydro::MemberHydrostatics& h = bm.members->hydrostatics();
      volume = h.volume;
      const Vec3 buoy(0.0, 0.0, rho * g * h.volume);
      b.rest_load.head<3>() += buoy;
      b.rest_load.tail<3>() += h.centre_of_buoyancy.cross(buoy);
    }
    bool wamit = false;
    for (const WamitGroup& grp : sys.groups())
      wamit = wamit || std::find(grp.bodies.begin(), grp.bodies.end(), static_cast<int>(k)) != grp.bodies.end();
    if (wamit) b.rest_load.setZero();
    b.force_scale = mass * g + rho * g * volume + 1.0;
    b.length_scale = 1.0;
    for (size_t i = 0; i < network.size(); ++i) {
      const lines::NetworkLine& l = network.line(i);
      bool mine = false;
      for (int e = 0; e < 2; ++e)
        if (l.end[e].body == static_cast<int>(slot)) {
          mine = true;
          b.length_scale = std::max(b.length_scale, l.end[e].point.norm());
        }
      if (!mine) continue;
      for (const lines::LineElement& el : l.model.elements())
        b.force_scale += el.length * std::abs(l.model.types[static_cast<size_t>(el.type)].wet_weight(rho, g));
    }
    out.push_back(std::move(b));
  }
  return out;
}

MatX system_mooring_stiffness(const MatX& kn, const std::vector<int>& bodies, size_t n) {
  MatX k = MatX::Zero(static_cast<Eigen::Index>(6 * n), static_cast<Eigen::Index>(6 * n));
  for (size_t i = 0; i < bodies.size(); ++i)
    for (size_t j = 0; j < bodies.size(); ++j)
      k.block<6, 6>(6 * bodies[i], 6 * bodies[j]) =
          kn.block<6, 6>(6 * static_cast<Eigen::Index>(i), 6 * static_cast<Eigen::Index>(j));
  return k;
}

}  // namespace coral::freq
