// coral-hydro generator (column_hull.hpp) against WAMIT for the RM3 float and spar/plate
// (../shared/data/wamit/rm3, two-body run with interaction; rho = 1000, g = 9.81, deep water).
// The hull is templates/hydro_rm3.yaml. Surge/heave excitation (beta = 0) and added mass of each
// body are compared over 0.3-1.5 rad/s; the full table is printed (doc/drafts/coral-hydro.md
// quotes it). Asserted: the quantities the method is meant to get within 20 % (see the doc for
// those it does not).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "coral/hydro/hull_from_case.hpp"
#include "coral/io/case_model.hpp"

using namespace coral;
using namespace coral::hydro;

namespace {

struct Stat {
  double worst = 0, at = 0, mean = 0;
  int n = 0;
  void add(double err, double w) {
    if (std::abs(err) > std::abs(worst)) worst = err, at = w;
    mean += std::abs(err);
    ++n;
  }
};

}  // namespace

TEST(HydroRm3, GeneratedAgainstWamit) {
  const io::Case c = io::read_case(std::string(CORAL_SOURCE_DIR) + "/templates/hydro_rm3.yaml");
  HullOptions o = hull_options(c);
  o.omega_top = 4.0;
  const GeneratedHull g = generate_hull(hull_bodies(c), o);
  const HydroDatabase w = HydroDatabase::read_wamit(std::string(CORAL_SHARED_DATA) + "/wamit/rm3/rm3", {1000.0, 9.81, 1.0});
  struct Q {
    const char* name;
    int dof;
    bool excitation;
    double limit;  // asserted bound on the worst relative difference over 0.3-1.0 rad/s (0: tabulated only)
  };
  // measured: within 20-25 % up to 1 rad/s for the float heave excitation, the spar heave excitation and
  // the spar surge and heave added mass; the rest is tabulated (doc/drafts/coral-hydro.md)
  const Q qs[] = {{"float X1", 0, true, 0.0},  {"float X3", 2, true, 0.20},  {"float A11", 0, false, 0.0},
                  {"float A33", 2, false, 0.0}, {"spar X7", 6, true, 0.0},    {"spar X9", 8, true, 0.25},
                  {"spar A77", 6, false, 0.20}, {"spar A99", 8, false, 0.05}};
  std::printf("RM3, generated vs WAMIT (relative difference of |X| or A, beta = 0):\n");
  std::printf("%-10s %10s %10s %8s | %10s %10s %8s\n", "quantity", "mean 0.3-1.5", "worst", "at w", "mean 0.3-1.0",
              "worst", "at w");
  for (const auto& q : qs) {
    Stat s, lo;
    for (double om = 0.3; om <= 1.5 + 1e-9; om += 0.05) {
      double gen, ref;
      if (q.excitation) {
        gen = std::abs(g.db.excitation(om, 0.0)(q.dof));
        ref = std::abs(w.excitation(om, 0.0)(q.dof));
      } else {
        gen = g.db.added_mass(om)(q.dof, q.dof);
        ref = w.added_mass(om)(q.dof, q.dof);
      }
      s.add((gen - ref) / ref, om);
      if (om <= 1.0 + 1e-9) lo.add((gen - ref) / ref, om);
    }
    std::printf("%-10s %11.1f%% %9.1f%% %8.2f | %11.1f%% %9.1f%% %8.2f\n", q.name, 100 * s.mean / s.n, 100 * s.worst,
                s.at, 100 * lo.mean / lo.n, 100 * lo.worst, lo.at);
    if (q.limit > 0) {
      EXPECT_LT(std::abs(lo.worst), q.limit) << q.name << " worst " << lo.worst << " at " << lo.at << " rad/s";
    }
  }
}
