// The committed coral-hydro databases (data/spar, etlp, tlp, semi_truss; data/README.md) read back
// through the WAMIT readers: damping positive semi-definite at every frequency (Haskind relation),
// heave restoring positive, A(0) and A(inf) rows present, excitation over the full circle, and the
// hull's heave force tending to rho g A_wp - w^2 A33(inf) in long waves.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "coral/hydro/hydro_database.hpp"

using namespace coral;
using namespace coral::hydro;

TEST(HydroDatabases, CommittedDataAreConsistent) {
  for (const char* name : {"spar", "etlp", "tlp", "semi_truss"}) {
    const std::string prefix = std::string(CORAL_SOURCE_DIR) + "/data/" + name + "/" + name;
    const HydroDatabase db = HydroDatabase::read_wamit(prefix, {1025.0, 9.80665, 1.0});
    ASSERT_TRUE(db.has_radiation() && db.has_a_zero() && db.has_a_infinite() && db.has_excitation() &&
                db.has_hydrostatics() && db.has_mean_drift(DriftMethod::kPressure))
        << name;
    // eigenvalues of the diagonally scaled B (B_ij / sqrt(B_ii B_jj), DOFs with B_ii > 0): >= -1e-5
    // (the Haskind B is rank deficient; 8 printed digits leave round-off of that order)
    double worst = 0;
    for (const MatX& b : db.damping_table()) {
      std::vector<Eigen::Index> idx;
      for (Eigen::Index i = 0; i < b.rows(); ++i)
        if (b(i, i) > 0) idx.push_back(i);
      MatX s(idx.size(), idx.size());
      for (size_t i = 0; i < idx.size(); ++i)
        for (size_t j = 0; j < idx.size(); ++j)
          s(i, j) = 0.5 * (b(idx[i], idx[j]) + b(idx[j], idx[i])) / std::sqrt(b(idx[i], idx[i]) * b(idx[j], idx[j]));
      if (idx.empty()) continue;
      Eigen::SelfAdjointEigenSolver<MatX> es(s);
      worst = std::min(worst, es.eigenvalues().minCoeff());
    }
    EXPECT_GT(worst, -1e-5) << name << ": damping not positive semi-definite (min eigenvalue of scaled B " << worst << ")";
    for (size_t b = 0; b < db.nbody(); ++b) {
      const double c33 = db.hydrostatics()(6 * b + 2, 6 * b + 2);
      EXPECT_GT(c33, 0.0) << name << " body " << b;
      // long waves: heave excitation -> C33 - w^2 A33(inf) (Froude-Krylov of the waterplane less the
      // inertia of the plates' and bottoms' added mass; Z ~ 1 at w = 0.02 rad/s)
      const double w = db.omega().front();
      const double x3 = std::abs(db.excitation(w, 0.0)(6 * b + 2));
      const double expect = c33 - w * w * db.a_infinite()(6 * b + 2, 6 * b + 2);
      EXPECT_NEAR(x3 / expect, 1.0, 0.03) << name << " body " << b << " X3(w_min) " << x3 << " expected " << expect;
    }
    EXPECT_GE(db.headings_deg().size(), 12u) << name;
    std::printf("%-10s %zu frequencies %.3f-%.3f rad/s, min eig(scaled B) = %.2e\n", name, db.omega().size(),
                db.omega().front(), db.omega().back(), worst);
  }
}
