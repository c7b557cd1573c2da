#include "coral/freq/mean_loads.hpp"

#include <cmath>

#include "coral/core/error.hpp"
#include "coral/env/wind_profile.hpp"
#include "coral/hydro/qtf_spectra.hpp"

namespace coral::freq {

double mean_wind_speed_10m(const io::WindSpec& w) {
  if (w.spectrum == "none" || !(w.speed > 0.0)) return 0.0;
  const env::WindProfile p = w.spectrum == "npd" ? env::WindProfile::npd(w.speed, w.reference_height)
                                                 : env::WindProfile::power_law(w.speed, w.reference_height);
  return p.u10();
}

Vec6 mean_wind_load(const std::vector<io::WindAreaSpec>& areas, const Vec3& /*position*/, const Mat3& rotation,
                    const io::WindSpec& wind, double air_density) {
  Vec6 load = Vec6::Zero();
  const double v = mean_wind_speed_10m(wind);
  if (v == 0.0) return load;
  const double h = wind.heading_deg * kDegToRad;
  const Vec3 dir(std::cos(h), std::sin(h), 0.0);
  for (const io::WindAreaSpec& a : areas) {
    const double c = a.coefficient ? *a.coefficient : 0.5 * air_density * a.cs * a.ch * a.area;  // [N/(m/s)^2]
    const Vec3 f = c * v * v * dir;
    const Vec3 r = rotation * a.centre;  // centre of pressure relative to the reference point, inertial axes
    load.head<3>() += f;
    load.tail<3>() += r.cross(f);
  }
  return load;
}

Vec6 mean_current_drag(const hydro::MorisonBody& members, const std::function<Vec3(const Vec3&)>& current) {
  Vec6 load = Vec6::Zero();
  for (const hydro::MorisonStrip& s : members.strips()) {
    const Vec3 u = current(s.x);
    const double ut = u.dot(s.t);
    const Vec3 un = u - ut * s.t;
    const double speed_n = un.norm();
    // ½ ρ C_d D |u_n| u_n per normal direction (D per direction for rectangular sections), axial on π D
    const Vec3 f = s.dl * (s.drag_e1 * speed_n * un.dot(s.e1) * s.e1 + s.drag_e2 * speed_n * un.dot(s.e2) * s.e2 +
                           s.drag_axial * std::abs(ut) * ut * s.t);
    load.head<3>() += f;
    load.tail<3>() += s.r.cross(f);
  }
  for (const hydro::MorisonPoint& p : members.points()) {
    if (!(p.drag > 0.0)) continue;
    const double ut = current(p.x).dot(p.t);
    const Vec3 f = p.drag * std::abs(ut) * ut * p.t;
    load.head<3>() += f;
    load.tail<3>() += p.r.cross(f);
  }
  return load;
}

std::optional<hydro::QtfTable> drift_table(const hydro::HydroDatabase& db, std::string* source) {
  std::optional<hydro::QtfTable> t;
  hydro::DriftMethod m{};
  if (db.has_qtf(hydro::QtfKind::kDifference)) {
    t = hydro::qtf_table(db.qtf(hydro::QtfKind::kDifference));
  } else if (hydro::preferred_drift_method(db, m)) {
    t = hydro::newman_table(db.mean_drift(m), hydro::NewmanForm::kArithmetic);
  }
  if (t && source) *source = t->source;
  return t;
}

Vec6 mean_drift_load(const hydro::QtfTable& table, size_t db_body, double yaw, const env::WaveSpectrum& spectrum,
                     const env::DirectionalSpreading& spreading, size_t directions, double heading_rad) {
  std::vector<size_t> dofs;
  for (size_t k = 0; k < 6; ++k) dofs.push_back(6 * db_body + k);
  Vec6 f = Vec6::Zero();
  if (spectrum.type() == env::WaveSpectrumType::none) return f;
  if (spectrum.is_regular()) {
    const auto& r = static_cast<const env::RegularWave&>(spectrum);
    for (size_t k = 0; k < 6; ++k)
      f[static_cast<Eigen::Index>(k)] =
          hydro::regular_mean_drift(table, dofs[k], r.amplitude(), r.omega(), (heading_rad - yaw) * kRadToDeg);
  } else {
    const env::FrequencyRange range = env::energy_range(spectrum, 1e-4);
    hydro::DirectionalSea sea = hydro::make_directional_sea(spectrum, spreading, directions, range.omega_min,
                                                            range.omega_max, 400);
    for (double& h : sea.heading_deg) h -= yaw * kRadToDeg;
    const hydro::SecondOrderSpectra s = hydro::second_order_spectra(sea, &table, nullptr, dofs);
    for (size_t k = 0; k < 6; ++k) f[static_cast<Eigen::Index>(k)] = s.mean[k];
  }
  // WAMIT axes -> inertial axes
  const Mat3 rz = Eigen::AngleAxisd(yaw, Vec3::UnitZ()).toRotationMatrix();
  f.head<3>() = rz * Vec3(f.head<3>());
  f.tail<3>() = rz * Vec3(f.tail<3>());
  return f;
}

}  // namespace coral::freq
