#include "common/frequency_model.hpp"

#include <algorithm>
#include <cmath>
#include <map>

#include "coral/core/interpolation.hpp"
#include "coral/core/log.hpp"
#include "coral/core/rotation.hpp"
#include "coral/core/text.hpp"
#include "common/sea_state_build.hpp"
#include "coral/env/spreading.hpp"
#include "coral/freq/natural_periods.hpp"
#include "coral/hydro/hydro_database.hpp"

namespace coral::app {

Mat6 rigid_body_mass_matrix(double mass, const Vec3& c, const Mat3& ig) {
  Mat6 m = Mat6::Zero();
  m.topLeftCorner<3, 3>() = mass * Mat3::Identity();
  m.topRightCorner<3, 3>() = -mass * skew(c);
  m.bottomLeftCorner<3, 3>() = mass * skew(c);
  m.bottomRightCorner<3, 3>() = ig + mass * (c.squaredNorm() * Mat3::Identity() - c * c.transpose());
  return m;
}

namespace {

Mat6 block_rotation(const Mat3& r) {
  Mat6 t = Mat6::Zero();
  t.topLeftCorner<3, 3>() = r;
  t.bottomRightCorner<3, 3>() = r;
  return t;
}

hydro::MorisonMember make_member(const io::MorisonMemberSpec& s, bool on_wamit_body) {
  hydro::MorisonMember m;
  m.name = s.name;
  m.end_a = s.end_a;
  m.end_b = s.end_b;
  m.diameter = s.diameter;
  m.width = s.width;
  m.height = s.height;
  m.inner_diameter = s.inner_diameter;
  if (s.loads.empty()) m.loads = on_wamit_body ? hydro::MemberLoads::kDrag : hydro::MemberLoads::kFull;
  else m.loads = s.loads == "full" ? hydro::MemberLoads::kFull : hydro::MemberLoads::kDrag;
  m.cd = s.cd;
  m.ca = s.ca;
  m.cm = s.cm.value_or(1.0 + s.ca);
  m.axial_cd = s.axial_cd;
  m.axial_ca = s.axial_ca;
  m.plate_area = s.end_plate_area;
  m.plate_ca = s.end_plate_ca;
  m.plate_cd = s.end_plate_cd;
  m.buoyancy = s.buoyancy.value_or(!on_wamit_body);
  m.elements = s.elements;
  return m;
}

/// Adds kResonancePoints frequencies within +-20 % of every natural frequency that falls inside the
/// grid, so that lightly damped resonance peaks of |H|^2 S are resolved by the trapezoid rule.
std::vector<double> refine_at_resonances(std::vector<double> grid, const std::vector<double>& natural_omega) {
  constexpr size_t kResonancePoints = 400;  // even: no point falls exactly on the natural frequency
  const double lo = grid.front(), hi = grid.back();
  for (double wn : natural_omega) {
    const double a = std::max(lo, 0.8 * wn), b = std::min(hi, 1.2 * wn);
    if (!(b > a)) continue;
    for (double w : linspace(a, b, kResonancePoints)) grid.push_back(w);
  }
  std::sort(grid.begin(), grid.end());
  std::vector<double> out;
  for (double w : grid)
    if (out.empty() || w - out.back() > 1e-12 * w) out.push_back(w);
  return out;
}

SeaState make_sea_state(const io::SeaStateSpec& ss, const io::EnvironmentSpec& env, std::pair<double, double> range,
                        const std::vector<double>& natural_omega) {
  SeaState out;
  out.name = ss.name;
  out.where = ss.where;
  out.spectrum = wave_spectrum_of(ss.waves);
  freq::SeaInput& in = out.input;
  in.name = ss.name;
  const double theta0 = ss.waves.heading_deg * kDegToRad;
  if (out.spectrum->is_regular()) {
    const auto* r = static_cast<const env::RegularWave*>(out.spectrum.get());
    in.regular = true;
    in.omega = {r->omega()};
    in.weight = {0.0};
    in.density = {0.0};
    in.amplitude = r->amplitude();
    in.beta = {theta0};
    in.beta_weight = {{1.0}};
    if (!ss.waves.spreading.type.empty()) throw InputError(ss.waves.spreading.where, "a regular wave cannot be spread");
    out.spreading = "none";
  } else {
    const double grid_lo = env::energy_range(*out.spectrum, 2.0 * kLowTailFraction).omega_min;
    const double grid_hi = env::energy_range(*out.spectrum, 2.0 * kHighTailFraction).omega_max;
    auto grid = linspace(grid_lo, grid_hi, kSpectralGridPoints);
    // keep the grid inside the hydrodynamic data and say how much energy that leaves out
    const double m0 = out.spectrum->moment(0);
    const double lo = std::max(grid.front(), range.first), hi = std::min(grid.back(), range.second);
    if (!(hi > lo))
      throw InputError(ss.where, "the wave spectrum (" + out.spectrum->describe() +
                                     ") lies outside the frequency range of the hydrodynamic data");
    if (lo > grid.front() || hi < grid.back()) grid = linspace(lo, hi, kSpectralGridPoints);
    grid = refine_at_resonances(std::move(grid), natural_omega);
    out.lost_energy_fraction = m0 > 0 ? 1.0 - (out.spectrum->cumulative(hi) - out.spectrum->cumulative(lo)) / m0 : 0.0;
    if (out.lost_energy_fraction > 0.01)
      log::warning("sea state '" + ss.name + "': " + format_number(100 * out.lost_energy_fraction, 3) +
                   " % of the wave energy lies outside the frequency range of the hydrodynamic data and is left out");
    in.omega = grid;
    in.weight.assign(grid.size(), 0.0);
    for (size_t k = 0; k < grid.size(); ++k) {
      const double left = k > 0 ? grid[k] - grid[k - 1] : 0.0;
      const double right = k + 1 < grid.size() ? grid[k + 1] - grid[k] : 0.0;
      in.weight[k] = 0.5 * (left + right);
      in.density.push_back(out.spectrum->density(grid[k]));
    }
    const env::DirectionalSpreading spreading = spreading_of(ss.waves, *out.spectrum, env.gravity);
    out.spreading = spreading.describe();
    const size_t ndir = ss.waves.spreading.type.empty() ? 1 : static_cast<size_t>(ss.waves.spreading.directions);
    const auto bins0 = spreading.discretise(ndir, grid[0]);
    for (const auto& b : bins0) in.beta.push_back(b.theta);
    in.beta_weight.assign(in.beta.size(), std::vector<double>(grid.size(), 0.0));
    for (size_t k = 0; k < grid.size(); ++k) {
      const auto bins = spreading.discretise(ndir, grid[k]);
      for (size_t j = 0; j < bins.size(); ++j) in.beta_weight[j][k] = bins[j].weight;
    }
  }
  if (ss.current.defined()) {
    const io::CurrentSpec cur = ss.current;
    const Vec3 dir(std::cos(cur.heading_deg * kDegToRad), std::sin(cur.heading_deg * kDegToRad), 0.0);
    in.current = [cur, dir](const Vec3& x) -> Vec3 { return x.z() > 0 ? Vec3::Zero() : Vec3(cur.speed_at(-x.z()) * dir); };
  }
  return out;
}

}  // namespace

FrequencyModel build_frequency_model(const io::Case& c) {
  FrequencyModel model;
  const hydro::Water water{c.environment.water_density, c.environment.gravity, c.environment.water_depth};
  std::vector<freq::BodyModel> bodies;
  std::vector<freq::WamitGroup> groups;
  std::map<std::string, size_t> group_of_prefix;
  for (size_t i = 0; i < c.bodies.size(); ++i) {
    const io::BodySpec& s = c.bodies[i];
    freq::BodyModel b;
    b.name = s.name;
    b.position = s.position;
    b.rotation = rotation_from_euler(s.orientation_deg * kDegToRad);
    const Mat6 t = block_rotation(b.rotation);
    const Mat6 m_body = s.has_mass_matrix ? s.mass_matrix : rigid_body_mass_matrix(s.mass, s.cog, s.inertia_cog);
    b.mass = t * m_body * t.transpose();
    b.cog = b.rotation * s.cog;
    const double g = c.environment.gravity;
    // weight term, counted once (CASE-FORMAT.md: hst_includes_weight)
    b.stiffness = freq::weight_stiffness(s.mass, b.cog, g);
    if (s.wamit) {
      if (s.wamit->weight == io::WamitSpec::Weight::kIncluded) b.stiffness.setZero();
      if (s.wamit->weight == io::WamitSpec::Weight::kOtherMass)
        b.stiffness -= freq::weight_stiffness(s.wamit->weight_mass, b.rotation * s.wamit->weight_cog, g);
    }
    b.stiffness += t * s.linear_stiffness * t.transpose();
    b.damping = t * s.linear_damping * t.transpose();
    b.quadratic_damping = s.quadratic_damping;  // acts on the DOF velocities as given
    if (!s.members.empty()) {
      std::vector<hydro::MorisonMember> members;
      for (const auto& ms : s.members) members.push_back(make_member(ms, s.wamit.has_value()));
      auto mb = std::make_shared<hydro::MorisonBody>(std::move(members), water, b.position, b.rotation);
      b.stiffness += mb->hydrostatics().stiffness;
      b.members = mb;
      if (mb->strips().empty()) log::warning(s.where.str() + ": no member of body '" + s.name + "' is under water");
    }
    if (s.wamit) {
      const io::WamitSpec& w = *s.wamit;
      if (std::abs(s.orientation_deg.x()) > 1e-12 || std::abs(s.orientation_deg.y()) > 1e-12)
        throw InputError(s.where, "a body with WAMIT data must be upright at rest (roll and pitch of orientation_deg = 0)");
      const std::string key = std::filesystem::weakly_canonical(w.prefix).string() + "|" + format_number(w.ulen);
      auto it = group_of_prefix.find(key);
      if (it == group_of_prefix.end()) {
        freq::WamitGroup grp;
        try {
          grp.db = std::make_shared<hydro::HydroDatabase>(
              hydro::HydroDatabase::read_wamit(w.prefix.string(), hydro::WamitOptions{c.environment.water_density, c.environment.gravity, w.ulen}));
        } catch (const InputError& e) {
          if (e.where().file.empty()) throw InputError(w.where, e.message());
          throw InputError(e.where(), e.message() + " (WAMIT data of body '" + s.name + "', " + w.where.str() + ")");
        }
        grp.origin = s.position;
        grp.yaw = s.orientation_deg.z() * kDegToRad;
        it = group_of_prefix.emplace(key, groups.size()).first;
        groups.push_back(grp);
      }
      freq::WamitGroup& grp = groups[it->second];
      if (static_cast<size_t>(w.body_index) > grp.db->nbody())
        throw InputError(w.where, "body_index " + std::to_string(w.body_index) + " but " + w.prefix.string() +
                                      " holds " + std::to_string(grp.db->nbody()) + " bodies");
      if ((s.position - grp.origin).norm() > 1e-9 || std::abs(s.orientation_deg.z() * kDegToRad - grp.yaw) > 1e-12)
        throw InputError(s.where, "bodies of one multi-body WAMIT run must share position and yaw (the WAMIT global "
                                  "origin); their relative positions are in the data");
      for (size_t k = 0; k < grp.db_bodies.size(); ++k)
        if (grp.db_bodies[k] == w.body_index - 1)
          throw InputError(w.where, "body_index " + std::to_string(w.body_index) + " is already used by body '" +
                                        c.bodies[static_cast<size_t>(grp.bodies[k])].name + "'");
      grp.bodies.push_back(static_cast<int>(i));
      grp.db_bodies.push_back(w.body_index - 1);
    }
    bodies.push_back(std::move(b));
  }
  for (const auto& g : groups)
    if (g.bodies.size() < g.db->nbody())
      model.notes.push_back("WAMIT database " + g.db->source() + " holds " + std::to_string(g.db->nbody()) +
                            " bodies; only " + std::to_string(g.bodies.size()) +
                            " are in the case: the coupling to the others is left out");
  model.system = std::make_unique<freq::FrequencySystem>(std::move(bodies), std::move(groups), water);
  const auto range = model.system->wamit_range();
  std::vector<double> natural_omega;
  for (const auto& m : freq::natural_modes(*model.system))
    if (m.omega > 0) natural_omega.push_back(m.omega);
  for (const auto& ss : c.sea_states) {
    if (ss.waves.spectrum == "none") continue;
    model.sea_states.push_back(make_sea_state(ss, c.environment, range, natural_omega));
  }
  for (const auto& p : c.points) model.points.push_back({p.name, c.body_index(p.body), p.point});
  return model;
}

}  // namespace coral::app
