#include "common/sim_loads_build.hpp"

#include <algorithm>
#include <cmath>

#include "coral/core/log.hpp"
#include "coral/core/rotation.hpp"
#include "coral/core/text.hpp"
#include "coral/env/airy.hpp"
#include "coral/freq/frequency_system.hpp"
#include "coral/hydro/hydro_diagnostics.hpp"
#include "coral/hydro/qtf_synthesis.hpp"
#include "coral/hydro/qtf_table.hpp"
#include "coral/hydro/retardation.hpp"
#include "coral/hydro/state_space.hpp"
#include "coral/hydro/state_space_fit.hpp"
#include "coral/sim/load_linear.hpp"
#include "coral/sim/load_morison.hpp"
#include "coral/sim/load_radiation.hpp"
#include "coral/sim/load_wave.hpp"
#include "coral/sim/load_wind.hpp"
#include "common/frequency_model.hpp"
#include "common/sea_state_build.hpp"

namespace coral::app {

namespace {

Mat6 block_rotation(const Mat3& r) {
  Mat6 t = Mat6::Zero();
  t.topLeftCorner<3, 3>() = r;
  t.bottomRightCorner<3, 3>() = r;
  return t;
}

Mat6 yaw_block(double yaw) { return block_rotation(Eigen::AngleAxisd(yaw, Vec3::UnitZ()).toRotationMatrix()); }

/// Local (group) tables T A Tᵀ of the group's bodies, in the order of g.bodies.
MatX group_matrix(const MatX& m, const freq::WamitGroup& g, const Mat6& t) {
  const auto n = static_cast<Eigen::Index>(6 * g.bodies.size());
  MatX out(n, n);
  for (size_t a = 0; a < g.bodies.size(); ++a)
    for (size_t b = 0; b < g.bodies.size(); ++b)
      out.block<6, 6>(static_cast<Eigen::Index>(6 * a), static_cast<Eigen::Index>(6 * b)) =
          t * m.block<6, 6>(6 * g.db_bodies[a], 6 * g.db_bodies[b]) * t.transpose();
  return out;
}

std::string body_note(const io::BodySpec& b, const std::string& s) { return "body '" + b.name + "': " + s; }

}  // namespace

SimLoads build_sim_loads(const io::Case& c, const io::TimeAnalysisSpec& time, std::span<const std::string> names,
                         const SimLoadOptions& opt) {
  SimLoads out;
  out.ramp = time.ramp;
  // system body -> case body
  std::vector<int> case_of;
  if (names.empty()) {
    for (size_t i = 0; i < c.bodies.size(); ++i) case_of.push_back(static_cast<int>(i));
  } else {
    for (const auto& n : names) {
      const int k = c.body_index(n);
      if (k < 0) throw InputError(time.where, "no body named '" + n + "' in the case");
      case_of.push_back(k);
    }
  }
  std::vector<int> sys_of(c.bodies.size(), -1);
  for (size_t i = 0; i < case_of.size(); ++i) sys_of[static_cast<size_t>(case_of[i])] = static_cast<int>(i);
  const int nsys = static_cast<int>(case_of.size());
  const Eigen::Index ndof = 6 * nsys;
  out.added_mass_infinite = MatX::Zero(ndof, ndof);

  const FrequencyModel fm = build_frequency_model(c);
  const freq::FrequencySystem& fs = *fm.system;
  const double rho = c.environment.water_density, g = c.environment.gravity;
  const bool exact_members = opt.member_buoyancy == SimLoadOptions::MemberBuoyancy::kExact;

  // ---- hydrostatics: C_h = C_total - C_weight - K_linear (- member hydrostatics when exact), F0 = buoyancy at rest
  {
    MatX ch = MatX::Zero(ndof, ndof);
    VecX f0 = VecX::Zero(ndof);
    bool any = false;
    for (int i = 0; i < nsys; ++i) {
      const int ci = case_of[static_cast<size_t>(i)];
      const io::BodySpec& s = c.bodies[static_cast<size_t>(ci)];
      const freq::BodyModel& bm = fs.bodies()[static_cast<size_t>(ci)];
      for (int j = 0; j < nsys; ++j) {
        const int cj = case_of[static_cast<size_t>(j)];
        ch.block<6, 6>(6 * i, 6 * j) = fs.stiffness().block<6, 6>(6 * ci, 6 * cj);
      }
      const Mat6 t = block_rotation(bm.rotation);
      Mat6 own = freq::weight_stiffness(s.mass, bm.cog, g) + t * s.linear_stiffness * t.transpose();
      double member_volume = 0.0;
      Vec3 member_cob = Vec3::Zero();
      if (bm.members) {
        member_volume = bm.members->hydrostatics().volume;
        member_cob = bm.members->hydrostatics().centre_of_buoyancy;
        if (exact_members) own += bm.members->hydrostatics().stiffness;
      }
      ch.block<6, 6>(6 * i, 6 * i) -= own;
      // buoyancy at rest
      double fb = 0.0;
      Vec3 cob = bm.cog;
      std::string how;
      if (s.wamit) {
        const io::WamitSpec& w = *s.wamit;
        const freq::WamitGroup* grp = nullptr;
        size_t slot = 0;
        for (const auto& gg : fs.groups())
          for (size_t k = 0; k < gg.bodies.size(); ++k)
            if (gg.bodies[k] == ci) grp = &gg, slot = k;
        const auto& mmx = grp ? grp->db->mmx() : std::nullopt;
        const size_t dbb = grp ? static_cast<size_t>(grp->db_bodies[slot]) : 0;
        if (w.weight == io::WamitSpec::Weight::kOtherMass) {
          fb = w.weight_mass * g;
          cob = bm.rotation * w.weight_cog;
          how = "buoyancy = weight of hst_includes_weight.mass (" + format_number(w.weight_mass) + " kg)";
        } else if (mmx && dbb < mmx->bodies.size() && mmx->bodies[dbb].volumes) {
          const double l3 = w.ulen * w.ulen * w.ulen;
          fb = rho * g * mmx->bodies[dbb].volumes->z() * l3;
          if (mmx->bodies[dbb].cob) cob = bm.rotation * (mmx->bodies[dbb].cob.value() * w.ulen);
          how = "buoyancy from the .mmx volume (" + format_number(mmx->bodies[dbb].volumes->z() * l3) + " m^3)";
        } else {
          fb = s.mass * g - (exact_members ? 0.0 : rho * g * member_volume);
          how = "buoyancy set equal to the weight at rest (no volume in the WAMIT data)";
        }
        out.notes.push_back(body_note(s, how));
      }
      Vec3 f(0.0, 0.0, fb);
      f0.segment<3>(6 * i) += f;
      f0.segment<3>(6 * i + 3) += cob.cross(f);
      if (!exact_members && member_volume > 0) {
        const Vec3 fm_(0.0, 0.0, rho * g * member_volume);
        f0.segment<3>(6 * i) += fm_;
        f0.segment<3>(6 * i + 3) += member_cob.cross(fm_);
      }
      any = any || fb != 0.0 || member_volume > 0;
    }
    if (any || ch.cwiseAbs().maxCoeff() > 0)
      out.loads.push_back(std::make_unique<sim::HydrostaticLoad>("hydrostatics", std::move(f0), std::move(ch)));
  }

  // ---- extra matrices and external forces
  for (int i = 0; i < nsys; ++i) {
    const io::BodySpec& s = c.bodies[static_cast<size_t>(case_of[static_cast<size_t>(i)])];
    const Mat6 t = block_rotation(fs.bodies()[static_cast<size_t>(case_of[static_cast<size_t>(i)])].rotation);
    const Mat6 b2 = opt.drag ? s.quadratic_damping : Mat6::Zero();
    if (s.linear_stiffness.cwiseAbs().maxCoeff() > 0 || s.linear_damping.cwiseAbs().maxCoeff() > 0 ||
        b2.cwiseAbs().maxCoeff() > 0)
      out.loads.push_back(std::make_unique<sim::LinearMatrixLoad>("matrices." + s.name, i,
                                                                  t * s.linear_stiffness * t.transpose(),
                                                                  t * s.linear_damping * t.transpose(), b2));
    if (s.external_force) {
      sim::ExternalForce f;
      f.force = s.external_force->force;
      f.moment = s.external_force->moment;
      f.point = s.external_force->point;
      f.start = s.external_force->start;
      f.ramp = s.external_force->ramp;
      f.release = s.external_force->release.value_or(-1.0);
      out.loads.push_back(std::make_unique<sim::ExternalForceLoad>("external." + s.name, i, f));
    }
  }

  // ---- radiation per WAMIT group
  if (opt.radiation != SimLoadOptions::Radiation::kNone) {
    for (size_t gi = 0; gi < fs.groups().size(); ++gi) {
      const freq::WamitGroup& grp = fs.groups()[gi];
      if (!grp.db->has_radiation()) continue;
      std::vector<int> dofs;
      bool all_in = true;
      for (int cb : grp.bodies) {
        if (sys_of[static_cast<size_t>(cb)] < 0) all_in = false;
        for (int k = 0; k < 6; ++k) dofs.push_back(6 * sys_of[static_cast<size_t>(cb)] + k);
      }
      if (!all_in) throw InputError(time.where, "every body of a multi-body WAMIT run must be in the simulation");
      const Mat6 t = yaw_block(grp.yaw);
      std::vector<MatX> a, b;
      for (size_t k = 0; k < grp.db->omega().size(); ++k) {
        a.push_back(group_matrix(grp.db->added_mass_table()[k], grp, t));
        b.push_back(group_matrix(grp.db->damping_table()[k], grp, t));
      }
      std::optional<MatX> given;
      if (grp.db->has_a_infinite()) given = group_matrix(grp.db->a_infinite(), grp, t);
      hydro::RetardationOptions ro;
      ro.dt = time.dt;
      // check band as coral-irf: 0.7 x the lowest irregular-frequency spike (Ogilvie A(inf) median, state-space fit)
      double lowest = 0.0;
      for (const auto& sp : hydro::irregular_frequency_spikes(*grp.db))
        if (lowest == 0.0 || sp.omega < lowest) lowest = sp.omega;
      ro.check_omega_max = 0.7 * lowest;
      const hydro::RetardationResult rr =
          hydro::compute_retardation(grp.db->omega(), a, b, given ? &*given : nullptr, ro);
      // A(inf): Ogilvie (consistent with K) for the pairs with a kernel, PER = 0 (or the last A) otherwise
      MatX ainf = given ? *given : a.back();
      sim::RadiationKernels kern;
      kern.dofs = dofs;
      kern.dt = time.dt;
      const size_t ns = std::max<size_t>(2, rr.samples_to_length());
      for (size_t p = 0; p < rr.pairs.size(); ++p) {
        const auto& pk = rr.pairs[p];
        if (pk.negligible) continue;
        ainf(static_cast<Eigen::Index>(pk.i), static_cast<Eigen::Index>(pk.j)) = pk.a_inf;
        sim::RadiationKernels::Pair q;
        q.i = static_cast<int>(pk.i);
        q.j = static_cast<int>(pk.j);
        for (size_t m = 0; m < ns && m < static_cast<size_t>(rr.k.rows()); ++m)
          q.k.push_back(rr.k(static_cast<Eigen::Index>(m), static_cast<Eigen::Index>(p)));
        q.k.resize(ns, 0.0);
        kern.pairs.push_back(std::move(q));
      }
      kern.a_inf = ainf;
      for (size_t i = 0; i < dofs.size(); ++i)
        for (size_t j = 0; j < dofs.size(); ++j)
          out.added_mass_infinite(dofs[i], dofs[j]) = ainf(static_cast<Eigen::Index>(i), static_cast<Eigen::Index>(j));
      const std::string name = "radiation." + c.bodies[static_cast<size_t>(grp.bodies.front())].name;
      out.notes.push_back(name + ": kernel length " + format_number(rr.kernel_length) + " s (" +
                          std::to_string(ns) + " samples), " + std::to_string(kern.pairs.size()) + " pairs");
      if (opt.radiation == SimLoadOptions::Radiation::kConvolution) {
        out.loads.push_back(std::make_unique<sim::RadiationLoad>(name, std::move(kern), opt.radiation_added_mass));
      } else {
        // the fit of coral-irf (hydro/state_space_fit.hpp: band below disturbed data, order, quality) with the
        // same A(inf) as the convolution (Ogilvie: K(i w) = B + i w (A - A(inf)) then decays like K(0)/(i w), which
        // a strictly proper rational function can follow; a PER = 0 value off by a little leaves a term growing with w)
        const MatX ainf_fit = ainf;
        hydro::RadiationFitOptions fo;
        fo.max_order = opt.state_space_max_order;
        fo.tolerance = opt.state_space_tolerance;
        // one fit per WAMIT group (its bodies share the coupled matrices), so one band for all of them: the
        // lowest state_space_omega_max a body of the group sets keeps every body's data limit (0 = none set: auto)
        for (int cb : grp.bodies)
          if (const auto& w = c.bodies[static_cast<size_t>(cb)].wamit; w && w->state_space_omega_max > 0)
            if (fo.band.omega_max <= 0 || w->state_space_omega_max < fo.band.omega_max)
              fo.band.omega_max = w->state_space_omega_max;
        const hydro::RadiationFit rf = hydro::fit_radiation_state_space(rr.omega, a, b, ainf_fit, rr, fo);
        for (const auto& wn : rf.warnings) log::warning(name + ": " + wn);
        const hydro::StateSpaceModel& ss = rf.model;
        const double worst = rf.worst_error();
        for (size_t i = 0; i < dofs.size(); ++i)
          for (size_t j = 0; j < dofs.size(); ++j)
            out.added_mass_infinite(dofs[i], dofs[j]) = ainf_fit(static_cast<Eigen::Index>(i), static_cast<Eigen::Index>(j));
        out.notes.push_back(name + ": state-space model with " + std::to_string(ss.states()) + " states fitted up to " +
                            format_number(rf.band.omega_max, 4) + " rad/s (" + rf.band.reason + ": " + rf.band.detail +
                            "), largest pair fit error " + format_number(100 * worst, 3) + " %, " +
                            (rf.passivity.passive ? "passive" : "not passive") +
                            (rf.silent.empty() ? std::string()
                                               : ", " + std::to_string(rf.silent.size()) + " pairs with noise-level damping not fitted"));
        out.loads.push_back(std::make_unique<sim::RadiationStateSpaceLoad>(name, dofs, ainf_fit, ss, time.dt,
                                                                            opt.radiation_added_mass));
      }
    }
  }

  // ---- environment of the run
  const io::SeaStateSpec* ss = nullptr;
  if (!c.sea_states.empty()) {
    const int k = time.sea_state.empty() ? 0 : c.sea_state_index(time.sea_state);
    if (k < 0) throw InputError(time.where, "analysis.time.sea_state '" + time.sea_state + "' is not a sea state of the case");
    ss = &c.sea_states[static_cast<size_t>(k)];
  }
  if (ss && ss->waves.spectrum != "none") out.waves = make_time_domain_sea(c, *ss, time).components;
  const env::WaveComponents& waves = out.waves;

  // ---- first-order excitation (WAMIT part; member inertia is in MorisonLoad)
  if (!waves.empty()) {
    CMatX coef = CMatX::Zero(ndof, static_cast<Eigen::Index>(waves.size()));
    CVecX f;
    bool any = false;
    for (size_t n = 0; n < waves.size(); ++n) {
      fs.excitation(waves.omega[n], waves.heading[n], f);
      const Complex an = waves.complex_amplitude(n);
      for (int i = 0; i < nsys; ++i) {
        const int ci = case_of[static_cast<size_t>(i)];
        CVec6 x = f.segment<6>(6 * ci);
        const auto& mb = fs.bodies()[static_cast<size_t>(ci)].members;
        if (mb) x -= mb->inertia_excitation(waves.omega[n], waves.heading[n]);
        coef.block<6, 1>(6 * i, static_cast<Eigen::Index>(n)) = an * x;
        any = any || x.cwiseAbs().maxCoeff() > 0;
      }
    }
    if (any) {
      using Mode = sim::WaveExcitationLoad::Mode;
      const Mode mode = opt.excitation == SimLoadOptions::Excitation::kDirect        ? Mode::kDirect
                        : opt.excitation == SimLoadOptions::Excitation::kPrecomputed ? Mode::kPrecomputed
                        : waves.size() < 64                                           ? Mode::kDirect
                                                                                      : Mode::kPrecomputed;
      auto load = std::make_unique<sim::WaveExcitationLoad>("waves.first_order", waves, coef, mode, time.ramp, time.dt,
                                                            time.duration);
      out.notes.push_back(std::string("first-order excitation: ") + std::to_string(waves.size()) + " components, " +
                          (mode == Mode::kDirect ? "summed directly" : load->uses_fft() ? "inverse FFT record" : "direct-sum record"));
      out.loads.push_back(std::move(load));
    }
  }

  // ---- second-order forces per WAMIT group
  if (!waves.empty() && opt.second_order != "none") {
    for (const auto& grp : fs.groups()) {
      const hydro::HydroDatabase& db = *grp.db;
      std::optional<hydro::QtfTable> diff, sum;
      const bool has_d = db.has_qtf(hydro::QtfKind::kDifference);
      hydro::DriftMethod m{};
      const bool has_drift = hydro::preferred_drift_method(db, m);
      if (opt.second_order == "qtf" && !has_d)
        throw InputError(time.where, "second-order source qtf: no .12d file for " + db.source());
      if (has_d && opt.second_order != "newman") diff = hydro::qtf_table(db.qtf(hydro::QtfKind::kDifference));
      else if (has_drift) diff = hydro::newman_table(db.mean_drift(m), hydro::NewmanForm::kArithmetic);
      else if (has_d) diff = hydro::newman_table_from_diagonal(db.qtf(hydro::QtfKind::kDifference), hydro::NewmanForm::kArithmetic);
      if (opt.sum_frequency && opt.second_order != "newman" && db.has_qtf(hydro::QtfKind::kSum))
        sum = hydro::qtf_table(db.qtf(hydro::QtfKind::kSum));
      if (!diff && !sum) continue;
      // components in the WAMIT axes with phases referred to the WAMIT origin
      env::WaveComponents rel = waves;
      for (size_t n = 0; n < rel.size(); ++n) {
        const double b = rel.heading[n];
        rel.phase[n] -= rel.wave_number[n] * (grp.origin.x() * std::cos(b) + grp.origin.y() * std::sin(b));
        rel.heading[n] -= grp.yaw;
      }
      std::vector<size_t> dbdofs;
      std::vector<int> sysdofs;
      for (size_t k = 0; k < grp.bodies.size(); ++k)
        for (int d = 0; d < 6; ++d) {
          dbdofs.push_back(static_cast<size_t>(6 * grp.db_bodies[k] + d));
          sysdofs.push_back(6 * sys_of[static_cast<size_t>(grp.bodies[k])] + d);
        }
      const auto nt = static_cast<size_t>(std::llround(time.duration / time.dt));
      hydro::SecondOrderRecord rec;
      try {
        const hydro::QtfSynthesis syn(rel, diff ? &*diff : nullptr, sum ? &*sum : nullptr, dbdofs);
        rec = syn.synthesise(time.dt, nt);
      } catch (const ConfigError& e) {
        throw InputError(ss->where, std::string("sea state '") + ss->name + "': second-order forces: " + e.what());
      }
      // rotate the records of every body from the WAMIT axes into the inertial axes
      const Mat3 r = Eigen::AngleAxisd(grp.yaw, Vec3::UnitZ()).toRotationMatrix();
      for (auto* parts : {&rec.difference, &rec.sum}) {
        if (parts->empty()) continue;
        for (size_t k = 0; k < grp.bodies.size(); ++k)
          for (int half = 0; half < 2; ++half)
            for (size_t s = 0; s < rec.time.size(); ++s) {
              Vec3 v;
              for (int d = 0; d < 3; ++d) v[d] = (*parts)[6 * k + 3 * half + d][static_cast<Eigen::Index>(s)];
              v = r * v;
              for (int d = 0; d < 3; ++d) (*parts)[6 * k + 3 * half + d][static_cast<Eigen::Index>(s)] = v[d];
            }
      }
      const std::string name = "waves.second_order." + c.bodies[static_cast<size_t>(grp.bodies.front())].name;
      out.notes.push_back(name + ": " + (diff ? diff->source : std::string("no difference part")) +
                          (sum ? " + " + sum->source : std::string()) + (rec.fft ? " (inverse FFT)" : " (direct double sum)"));
      out.loads.push_back(std::make_unique<sim::SecondOrderLoad>(name, rec, sysdofs, time.ramp, rec.fft));
    }
  }

  // ---- Morison members
  sim::CurrentProfile current;
  if (ss && ss->current.defined()) {
    current.heading = ss->current.heading_deg * kDegToRad;
    current.depth = ss->current.depth;
    current.speed = ss->current.speed;
  }
  for (int i = 0; i < nsys; ++i) {
    const int ci = case_of[static_cast<size_t>(i)];
    const freq::BodyModel& bm = fs.bodies()[static_cast<size_t>(ci)];
    if (!bm.members || bm.members->strips().empty()) continue;
    sim::MorisonOptions mo;
    mo.ramp = time.ramp;
    mo.wheeler = opt.wheeler;
    mo.exact_buoyancy = exact_members;
    mo.drag = opt.drag;
    mo.depth = c.environment.water_depth;
    mo.rho = rho;
    mo.g = g;
    out.loads.push_back(std::make_unique<sim::MorisonLoad>("morison." + bm.name, i, *bm.members, bm.position, bm.rotation,
                                                           waves, current, mo));
  }

  // ---- wind
  if (ss && ss->wind.spectrum != "none") {
    const TimeDomainWind wind = make_time_domain_wind(*ss, time, WindOptions{});
    out.wind_mean_speed = wind.mean_speed;
    const auto nt = static_cast<size_t>(std::ceil(time.duration / time.dt)) + 2;
    if (wind.components.size() > 0) out.wind_speed = env::wind_speed_record(wind.components, time.dt, nt);
    else out.wind_speed.assign(1, wind.mean_speed);
    for (int i = 0; i < nsys; ++i) {
      const io::BodySpec& s = c.bodies[static_cast<size_t>(case_of[static_cast<size_t>(i)])];
      if (s.wind_areas.empty()) continue;
      const Mat3 r0 = fs.bodies()[static_cast<size_t>(case_of[static_cast<size_t>(i)])].rotation;
      std::vector<sim::WindArea> areas;
      for (const auto& a : s.wind_areas) {
        sim::WindArea w;
        w.centre = a.centre;
        w.coefficient = a.coefficient ? *a.coefficient : 0.5 * c.environment.air_density * a.cs * a.ch * a.area;
        areas.push_back(w);
      }
      (void)r0;
      out.loads.push_back(std::make_unique<sim::WindLoad>("wind." + s.name, i, std::move(areas), out.wind_speed, time.dt,
                                                          ss->wind.heading_deg * kDegToRad, time.ramp,
                                                          opt.wind_relative_velocity));
    }
  }
  return out;
}

}  // namespace coral::app
