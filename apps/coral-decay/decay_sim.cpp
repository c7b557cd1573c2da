#include "decay_sim.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>

#include "common/frequency_model.hpp"
#include "common/sim_model_build.hpp"
#include "coral/core/error.hpp"
#include "coral/core/rotation.hpp"
#include "coral/core/text.hpp"
#include "coral/freq/natural_periods.hpp"
#include "coral/sim/rigid_body.hpp"
#include "coral/sim/simulator.hpp"

namespace coral::app {

namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

/// A constant generalised force along one DOF of one body while enabled (the "released static
/// force" of a decay test: on during the static solve, off from t0).
class DofForce final : public sim::Load {
 public:
  DofForce(int body, int dof, double value) : body_(body), dof_(dof), value_(value) {}
  const std::string& name() const override { return name_; }
  void add(const sim::SystemState&, Eigen::Ref<VecX> force, sim::LoadJacobian*) const override {
    if (enabled_) force[6 * body_ + dof_] += value_;
  }
  void set_enabled(bool on) { enabled_ = on; }

 private:
  std::string name_ = "decay_force";
  int body_, dof_;
  double value_;
  bool enabled_ = true;
};

/// Small-motion displacement (x - x0, rotation vector of R R0^T) of a body state [m, rad].
Vec6 displacement(const sim::BodyState& s, const sim::RigidBody& b) {
  Vec6 d;
  d << s.position - b.rest_position, sim::so3_log(s.rotation * b.rest_rotation.transpose());
  return d;
}

}  // namespace

std::vector<double> rao_natural_periods(const io::Case& c, std::string& note) {
  std::vector<double> periods(6 * c.bodies.size(), kNaN);
  try {
    const FrequencyModel model = build_frequency_model(c);
    const auto modes = freq::natural_modes(*model.system);
    std::vector<double> share(periods.size(), 0.0);
    for (const auto& m : modes) {
      const size_t k = 6 * static_cast<size_t>(m.body) + static_cast<size_t>(m.dof);
      if (k < periods.size() && std::isfinite(m.period) && m.energy_share > share[k]) {
        periods[k] = m.period;
        share[k] = m.energy_share;
      }
    }
  } catch (const std::exception& e) {
    note = std::string("coral-rao natural periods not available: ") + e.what();
  }
  return periods;
}

std::vector<io::DecayTestSpec> decay_tests(const io::Case& c) {
  if (!c.decay.tests.empty()) return c.decay.tests;
  std::vector<io::DecayTestSpec> tests;
  for (const auto& b : c.bodies)
    for (int d = 0; d < 6; ++d) {
      io::DecayTestSpec t;
      t.body = b.name;
      t.dof = d;
      t.name = b.name + "_" + dof_name(d);
      t.displacement = is_rotation(d) ? c.decay.rotation : c.decay.displacement;
      t.where = c.decay.where;
      tests.push_back(t);
    }
  return tests;
}

DecayRecord simulate_decay(const io::Case& c, const io::DecayTestSpec& test, double rao_period,
                           const std::function<void(const std::string&)>& progress) {
  const io::DecayAnalysisSpec& spec = c.decay;
  const int ib = c.body_index(test.body);
  if (ib < 0) throw InputError(test.where, "no body named '" + test.body + "'");
  DecayRecord rec;
  rec.name = test.name;
  rec.body = test.body;
  rec.dof = test.dof;
  rec.rotation = is_rotation(test.dof);
  rec.channel = test.body + "." + dof_name(test.dof);
  rec.rao_period = rao_period;
  const bool known = std::isfinite(rao_period) && rao_period > 0.0;
  double duration = test.duration > 0 ? test.duration : spec.duration;
  if (!(duration > 0)) duration = known ? std::clamp(20.0 * rao_period, 120.0, 3600.0) : 600.0;
  double dt = test.dt > 0 ? test.dt : spec.dt;
  if (!(dt > 0)) dt = known ? std::clamp(rao_period / 200.0, 0.01, 0.5) : 0.1;
  if (dt * 8 > duration) throw InputError(test.where, "dt " + format_number(dt, 4) + " s leaves fewer than 8 steps");

  // Calm water unless a sea state is asked for: the loads see only that sea state.
  io::Case model = c;
  model.sea_states.clear();
  if (!spec.sea_state.empty()) model.sea_states.push_back(c.sea_states[static_cast<size_t>(c.sea_state_index(spec.sea_state))]);
  io::TimeAnalysisSpec time = c.time;
  time.defined = true;
  time.sea_state = spec.sea_state;
  time.duration = duration;
  time.dt = dt;
  if (spec.sea_state.empty()) time.ramp = 0.0;
  else if (!(time.ramp > 0.0)) time.ramp = std::min(0.1 * duration, 100.0);
  SimModelOptions mo;
  mo.static_start = false;  // solved below, with the test force when there is one
  mo.loads = sim_model_options(c).loads;
  mo.loads.drag = spec.drag;
  mo.loads.radiation = spec.radiation == "none"          ? SimLoadOptions::Radiation::kNone
                       : spec.radiation == "state-space" ? SimLoadOptions::Radiation::kStateSpace
                                                         : SimLoadOptions::Radiation::kConvolution;
  mo.lines = true;
  SimModel sm = build_sim_model(model, time, mo);
  for (auto& n : sm.notes) rec.notes.push_back(n);
  sim::Simulator& s = *sm.simulator;
  DofForce* force = nullptr;
  if (test.force) {
    auto f = std::make_unique<DofForce>(ib, test.dof, *test.force);
    force = f.get();
    s.add_load(std::move(f));
  }
  const sim::RigidBody body = s.body_properties(static_cast<size_t>(ib));
  if (force) {
    // equilibrium without the force first (the reference of the decay), then the offset under it
    force->set_enabled(false);
    int it = s.solve_static();
    rec.equilibrium = displacement(s.body(static_cast<size_t>(ib)), body)[test.dof];
    force->set_enabled(true);
    it += s.solve_static();
    force->set_enabled(false);
    rec.notes.push_back("static equilibria without and with the test force in " + std::to_string(it) +
                        " Newton iterations; the force is released at t0");
    rec.excitation = "force";
    rec.initial = *test.force;
  } else {
    if (spec.static_equilibrium)
      rec.notes.push_back("static equilibrium in " + std::to_string(s.solve_static()) + " Newton iterations");
    rec.equilibrium = displacement(s.body(static_cast<size_t>(ib)), body)[test.dof];
    sim::BodyState st = s.body(static_cast<size_t>(ib));
    const double d = test.displacement.value_or(rec.rotation ? spec.rotation : spec.displacement);
    if (rec.rotation) {
      Vec3 th = Vec3::Zero();
      th[test.dof - 3] = d;
      st.rotation = sim::so3_exp(th) * st.rotation;
    } else {
      st.position[test.dof] += d;
    }
    st.velocity.setZero();
    st.angular_velocity.setZero();
    s.set_body_state(static_cast<size_t>(ib), st);
    rec.excitation = "displacement";
    rec.initial = d;
  }
  if (!spec.sea_state.empty()) rec.equilibrium = kNaN;  // mean environmental loads move it
  s.initialise();
  const auto steps = static_cast<size_t>(std::llround(duration / dt));
  rec.time.reserve(steps + 1);
  rec.value.reserve(steps + 1);
  for (int k = 0; k < 6; ++k) {
    if (k == test.dof) continue;
    rec.extra_names.push_back(test.body + "." + dof_name(k));
    rec.extra_units.push_back(is_rotation(k) ? "deg" : "m");
    rec.extra_values.emplace_back();
    rec.extra_values.back().reserve(steps + 1);
  }
  auto sample = [&](const sim::Simulator& sm) {
    const Vec6 x = displacement(sm.body(static_cast<size_t>(ib)), body);
    rec.time.push_back(sm.time());
    rec.value.push_back(x[test.dof]);
    size_t e = 0;
    for (int k = 0; k < 6; ++k)
      if (k != test.dof) rec.extra_values[e++].push_back(is_rotation(k) ? x[k] * kRadToDeg : x[k]);
  };
  sample(s);
  progress("decay " + test.name + ": " + format_number(duration, 5) + " s at dt " + format_number(dt, 4) + " s ...");
  const auto t0 = std::chrono::steady_clock::now();
  s.run(s.time() + static_cast<double>(steps) * dt, sample);
  rec.wall_time = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  rec.steps = s.steps();
  return rec;
}

}  // namespace coral::app
