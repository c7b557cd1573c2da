// Radiation memory by convolution vs by the fitted state-space model (issue 5, "Radiation": a free
// decay of a WAMIT body with convolution vs with the state-space model agree within 2 %). Free decays
// from an initial offset, no waves, no extra damping (radiation is the only damping), sim::Simulator
// with the loads of app::build_sim_loads, dt = 0.05 s:
//  - WEC-Sim hemisphere (shared/data/wamit/hemisphere, R = 5 m, depth 50 m; soft surge/sway spring
//    1.1e5 N/m), 60 s: surge, sway, heave, roll, pitch (yaw has neither stiffness nor radiation);
//  - ITI barge (shared/data/wamit/barge, 40 x 40 m, draft 4 m, depth 150 m; soft surge/sway springs
//    2e5 N/m, yaw spring 2e8 N m/rad), 120 s: all six DOFs.
// Checks per DOF: max over the record of |x_conv - x_ss| within 2 % of the initial offset, and the
// mean period of the zero up-crossings (while |x_conv| is still above 5 % of the offset) within 2 %.
// The state-space model is the one coral-irf writes (hydro/state_space_fit.hpp: band below the
// disturbed data, automatic order with 1 % target).
#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <string>
#include <tuple>

#include "coral/core/log.hpp"
#include "coral/core/rotation.hpp"
#include "coral/io/case_model.hpp"
#include "coral/sim/simulator.hpp"
#include "common/sim_loads_build.hpp"
#include "rao_comparison.hpp"

using namespace coral;

namespace {

// the bodies of tests/support/rao_comparison.hpp in calm water without damping
const std::string kHemisphere = test::wamit_body_case(test::hemisphere_body());
const std::string kBarge = test::wamit_body_case(test::barge_body());

/// Free decay of body 0 in `dof` from `offset` [m | rad]; returns the DOF's record (every step).
std::vector<double> decay(const std::string& text, const std::string& name, app::SimLoadOptions::Radiation radiation, int dof,
                          double offset, std::vector<std::string>& notes) {
  const io::Case c = io::read_case(test::write_case(name, text));
  app::SimLoadOptions opt;
  opt.radiation = radiation;
  test::SimWithLoads run = test::simulator_with_loads(c, opt);
  notes = run.loads.notes;
  sim::Simulator& s = *run.simulator;
  sim::BodyState st;
  st.position = c.bodies[0].position;
  if (dof < 3) st.position[dof] += offset;
  else {
    Vec3 th = Vec3::Zero();
    th[dof - 3] = offset;
    st.rotation = sim::so3_exp(th);
  }
  s.set_body_state(0, st);
  s.initialise();
  std::vector<double> out;
  s.run(c.time.duration, [&](const sim::Simulator& sm) {
    const sim::BodyState& q = sm.body(0);
    out.push_back(dof < 3 ? q.position[dof] - c.bodies[0].position[dof] : sim::so3_log(q.rotation)[dof - 3]);
  });
  return out;
}

/// Mean interval of the zero up-crossings of x before step `end` [s].
double mean_period(const std::vector<double>& x, double dt, size_t end) {
  std::vector<double> up;
  for (size_t k = 1; k < std::min(end, x.size()); ++k)
    if (x[k - 1] < 0 && x[k] >= 0) up.push_back(dt * (static_cast<double>(k - 1) + x[k - 1] / (x[k - 1] - x[k])));
  if (up.size() < 2) return 0.0;
  return (up.back() - up.front()) / static_cast<double>(up.size() - 1);
}

struct DecayCase {
  int dof;
  double offset;  ///< [m | rad]
};

void compare_decays(const std::string& text, const std::string& body, const std::vector<DecayCase>& cases) {
  static const char* names[] = {"surge", "sway", "heave", "roll", "pitch", "yaw"};
  constexpr double dt = 0.05;
  bool printed_notes = false;
  for (const DecayCase& k : cases) {
    const auto t0 = std::chrono::steady_clock::now();
    std::vector<std::string> notes_c, notes_s;
    const auto xc = decay(text, body, app::SimLoadOptions::Radiation::kConvolution, k.dof, k.offset, notes_c);
    const auto xs = decay(text, body, app::SimLoadOptions::Radiation::kStateSpace, k.dof, k.offset, notes_s);
    const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    if (!printed_notes)
      for (const auto& n : notes_s) std::printf("  note: %s\n", n.c_str());
    printed_notes = true;
    ASSERT_EQ(xc.size(), xs.size());
    double worst = 0.0;
    size_t at = 0, end = 0;
    for (size_t n = 0; n < xc.size(); ++n) {
      if (std::abs(xc[n] - xs[n]) > worst) worst = std::abs(xc[n] - xs[n]), at = n;
      if (std::abs(xc[n]) >= 0.05 * k.offset) end = n + 1;
    }
    const double tc = mean_period(xc, dt, end), ts = mean_period(xs, dt, end);
    // first extreme after release (the trough half a period later): amplitude of the first half cycle
    double ac = 0, as = 0;
    for (size_t n = 0; n < xc.size() && dt * static_cast<double>(n) <= tc; ++n)
      ac = std::min(ac, xc[n] / k.offset), as = std::min(as, xs[n] / k.offset);
    const std::string what = body + " " + names[k.dof];
    std::printf("%-16s conv (expected) vs state space (actual): max |x_conv - x_ss| %.3f %% of the offset at t = %.2f s; "
                "period %.4f s vs %.4f s (%+.3f %%); first trough %.4f vs %.4f of the offset; %.2f s wall\n",
                what.c_str(), 100 * worst / k.offset, dt * static_cast<double>(at), tc, ts, 100 * (ts / tc - 1), ac, as, wall);
    EXPECT_LT(worst / k.offset, 0.02) << what << ": max |x_conv - x_ss| = " << 100 * worst / k.offset
                                      << " % of the offset (limit 2 %) at t = " << dt * static_cast<double>(at) << " s";
    EXPECT_GT(tc, 0.0) << what << ": no zero up-crossing in the convolution record";
    EXPECT_NEAR(ts / tc, 1.0, 0.02) << what << ": period convolution (expected) " << tc << " s, state space (actual) " << ts
                                    << " s";
  }
}

/// The note of app::build_sim_loads on the state-space radiation model of case `text` (fit band, order);
/// `max_order` caps the fit order per pair (the option's default 10 when 0).
std::string state_space_note(const std::string& name, const std::string& text, size_t max_order = 0) {
  const io::Case c = io::read_case(test::write_case(name, text));
  app::SimLoadOptions opt;
  opt.radiation = app::SimLoadOptions::Radiation::kStateSpace;
  if (max_order > 0) opt.state_space_max_order = max_order;
  const app::SimLoads loads = app::build_sim_loads(c, c.time, {}, opt);
  for (const auto& n : loads.notes)
    if (n.find("state-space model") != std::string::npos) return n;
  return std::string();
}

}  // namespace

TEST(SimLoadsRadiation, ConvolutionMatchesStateSpaceInFreeDecay) {
  const double deg2 = 2.0 * kDegToRad;
  compare_decays(kHemisphere, "hemisphere",
                 {{0, 0.5}, {1, 0.5}, {2, 0.5}, {3, deg2}, {4, deg2}});
}

TEST(SimLoadsRadiation, ConvolutionMatchesStateSpaceInFreeDecayBarge) {
  const double deg2 = 2.0 * kDegToRad;
  compare_decays(kBarge, "barge", {{0, 0.5}, {1, 0.5}, {2, 0.5}, {3, deg2}, {4, deg2}, {5, deg2}});
}

// bodies[].hydrodynamics.wamit.state_space_omega_max: a value sets the fit band of the state-space
// option (note "fitted up to 4 rad/s (user"), `auto` keeps eq. (2) (hemisphere: 0.7 x 8.22 rad/s);
// a value out of [0.001, 1000] rad/s is an InputError naming the key.
TEST(SimLoadsRadiation, FitBandCaseKey) {
  auto with_key = [](const std::string& value) {
    test::WamitBodyCase k = test::hemisphere_body();
    k.wamit_keys = ", state_space_omega_max: " + value;
    return test::wamit_body_case(k);
  };
  auto band_note = [&](const std::string& value) { return state_space_note("hemisphere_band", with_key(value)); };
  const std::string user = band_note("4.0"), automatic = band_note("auto");
  std::printf("key 4.0: %s\nkey auto: %s\n", user.c_str(), automatic.c_str());
  EXPECT_NE(user.find("fitted up to 4 rad/s (user"), std::string::npos) << user;
  EXPECT_NE(automatic.find("fitted up to 5.754 rad/s (negative damping"), std::string::npos) << automatic;
  EXPECT_THROW(io::read_case(test::write_case("hemisphere_band_bad", with_key("-2"))), InputError);
}

// The bodies of one WAMIT run share one state-space fit (coupled matrices), so one band: the lowest
// state_space_omega_max any of them sets, whichever body sets it (RM3 float and spar, one group; the
// lower value on the first body, which the last body's value used to override, and one body alone).
// Only the band is checked: order 2 per pair keeps the 12-DOF fit cheap (its fit-quality warnings are
// silenced).
TEST(SimLoadsRadiation, FitBandOfAGroupIsTheLowestBodyValue) {
  auto band_note = [](const std::string& float_key, const std::string& spar_key) {
    auto body = [](const std::string& name, int index, const char* mass, const char* cog, const std::string& key) {
      return "  - name: " + name + "\n    mass: " + mass + "\n    centre_of_gravity: " + cog +
             "\n    radii_of_gyration: [5, 5, 5]\n    hydrodynamics:\n      wamit: {path: " + std::string(CORAL_SHARED_DATA) +
             "/wamit/rm3/rm3, ulen: 1, body_index: " + std::to_string(index) + ", hst_includes_weight: false" +
             (key.empty() ? "" : ", state_space_omega_max: " + key) + "}\n";
    };
    const std::string text = "coral: 1\nname: rm3-band\nenvironment: {water_depth: 1000, water_density: 1000, gravity: 9.81}\n"
                             "bodies:\n" + body("float", 1, "727010", "[0, 0, -0.72]", float_key) +
                             body("spar", 2, "878300", "[0, 0, -21.29]", spar_key) +
                             "analysis:\n  time: {duration: 10, dt: 0.05, ramp: 0, seed: 1}\n";
    return state_space_note("rm3_band", text, 2);
  };
  const coral::log::Level level = coral::log::level();
  coral::log::set_level(coral::log::Level::kError);
  for (const auto& [f, sp, want] :
       {std::tuple<std::string, std::string, std::string>{"2.0", "3.0", "2"}, {"", "2.5", "2.5"}}) {
    const std::string note = band_note(f, sp);
    std::printf("float %s, spar %s: %s\n", f.empty() ? "-" : f.c_str(), sp.empty() ? "-" : sp.c_str(), note.c_str());
    EXPECT_NE(note.find("fitted up to " + want + " rad/s (user"), std::string::npos)
        << "float key " << f << ", spar key " << sp << ": expected the band to end at " << want << " rad/s; note: " << note;
  }
  coral::log::set_level(level);
}
