// Fast kernels of the line step: the residual-only element kernel (dynamic_element without tangent,
// linear terms precomputed) against the residual of the full kernel (the tangent path), and the
// fixed-bandwidth (14) band substitutions against a dense solve.
#include <gtest/gtest.h>

#include <cmath>

#include "coral/lines/line_band.hpp"
#include "coral/lines/line_dynamic_element.hpp"
#include "coral/lines/line_statics.hpp"

using namespace coral;
using namespace coral::lines;

namespace {

/// Chain on a seabed with friction and damping, current, a clump weight, partly above the water.
LineModel kernel_line() {
  LineModel m;
  m.name = "kernel";
  LineType t;
  t.name = "chain";
  t.diameter = 0.12;
  t.mass_per_length = 300.0;
  t.displaced_area = 0.04;
  t.ea = 6e8;
  t.ei = 1e4;
  t.cd = 2.4;
  t.ca = 1.0;
  t.cd_axial = 0.4;
  t.ca_axial = 0.5;
  m.types = {t};
  m.segments = {{0, 300.0, 6}};
  m.end_a = {LineEnd::Kind::kPinned, Vec3(-250.0, 0.0, -100.0), Vec3::UnitZ(), "anchor"};
  m.end_b = {LineEnd::Kind::kPinned, Vec3(0.0, 0.0, 0.05), Vec3::UnitZ(), "top"};
  m.seabed.enabled = true;
  m.seabed.depth = 100.0;
  m.seabed.stiffness = 1e5;
  m.seabed.damping = 1e4;
  m.seabed.friction = 0.5;
  m.current.heading_rad = 0.3;
  m.current.depth = {0.0, 50.0, 100.0};
  m.current.speed = {1.2, 0.5, 0.1};
  Attachment clump;
  clump.s = 130.0;
  clump.mass = 2e3;
  clump.volume = 0.1;
  m.attachments = {clump};
  m.build();
  return m;
}

}  // namespace

TEST(LineKernels, ResidualKernelMatchesFullKernel) {
  const LineModel m = kernel_line();
  const StaticSolution st = solve_statics(m);
  for (StretchLaw law : {StretchLaw::kHookean, StretchLaw::kGarrett}) {
    for (double zeta : {0.0, 0.3}) {
      DynamicEvalContext ctx;
      ctx.model = &m;
      ctx.static_model = &m;
      ctx.stretch = law;
      ctx.cm = 1.0 / (0.25 * 0.01);
      ctx.cc = 0.5 / (0.25 * 0.1);
      ctx.cache_seabed();
      double worst = 0.0;
      for (int e = 0; e < m.element_count(); ++e) {
        const DynamicElementData d = make_dynamic_element_data(m, e, 1e-3, zeta);
        double y[15], v[15], a[15], yref[15];
        for (int k = 0; k < 15; ++k) {
          // the static shape, pushed into the seabed and moving (so every term is active)
          y[k] = st.y[8 * e + k] + 0.05 * std::sin(1.0 + 3.0 * k + e);
          v[k] = 0.4 * std::cos(2.0 + k + 0.5 * e);
          a[k] = 0.3 * std::sin(0.5 + 2.0 * k - e);
          yref[k] = st.y[8 * e + k] + 0.02 * std::cos(k + e);
        }
        Vec3 uw[kGaussPoints], duw[kGaussPoints];
        for (int g = 0; g < kGaussPoints; ++g) {
          uw[g] = Vec3(0.5 + 0.1 * g, -0.2, 0.1 * std::sin(g));
          duw[g] = Vec3(-0.1, 0.3 * g, 0.05);
        }
        for (bool waves : {false, true}) {
          Vec15 R_fast, R_full;
          Mat15 K;
          dynamic_element_residual(ctx, d, y, v, a, yref, waves ? uw : nullptr, waves ? duw : nullptr, R_fast);
          dynamic_element(ctx, d, y, v, a, yref, waves ? uw : nullptr, waves ? duw : nullptr, R_full, &K);
          const double scale = std::max(1.0, R_full.cwiseAbs().maxCoeff());
          const double err = (R_fast - R_full).cwiseAbs().maxCoeff() / scale;
          worst = std::max(worst, err);
          EXPECT_LT(err, 1e-12) << "element " << e << " law " << static_cast<int>(law) << " zeta " << zeta
                                << " waves " << waves << ": residual kernel vs full kernel, relative max difference "
                                << err << " (max |R| " << scale << ")";
        }
      }
      std::printf("residual kernel vs full kernel (law %d, zeta %.1f): worst relative difference %.3g\n",
                  static_cast<int>(law), zeta, worst);
    }
  }
}

TEST(LineKernels, ResidualIsContinuousAcrossTheWaterLine) {
  // The top element of kernel_line() reaches z = +0.05 m, inside the ±D/2 band where the drag is
  // faded by the submerged fraction. Lifting it through z = 0 in small steps, the residual must
  // change by O(step): a current cut off at z = 0 made it jump by half the surface drag (the riser
  // line Newton of the 3-hour 1000-year storm cycled between two iterates on that jump).
  const LineModel m = kernel_line();
  const StaticSolution st = solve_statics(m);
  DynamicEvalContext ctx;
  ctx.model = &m;
  ctx.static_model = &m;
  ctx.cm = 1.0 / (0.25 * 0.01);
  ctx.cc = 0.5 / (0.25 * 0.1);
  ctx.cache_seabed();
  const int e = m.element_count() - 1;
  const DynamicElementData d = make_dynamic_element_data(m, e, 1e-3, 0.0);
  double v[15] = {}, a[15] = {}, y0[15];
  for (int k = 0; k < 15; ++k) y0[k] = st.y[8 * e + k];
  const double dz = 1e-4;  // [m] lift per step, over ±3 m: every Gauss point near the top crosses z = 0
  const int half = 30000;
  double worst = 0.0, worst_z = 0.0;
  Vec15 R_prev;
  for (int step = 0; step <= 2 * half; ++step) {
    double y[15];
    for (int k = 0; k < 15; ++k) y[k] = y0[k];
    for (int node : {0, 8}) y[node + 2] += (step - half) * dz;  // both end positions, z component
    Vec15 R;
    Mat15 K;
    dynamic_element(ctx, d, y, v, a, nullptr, nullptr, nullptr, R, &K);
    if (step > 0) {
      const double jump = (R - R_prev).cwiseAbs().maxCoeff();
      if (jump > worst) {
        worst = jump;
        worst_z = y[10];
      }
    }
    R_prev = R;
  }
  // Smooth terms change by |∂R/∂z| dz per step: the buoyancy fade over one diameter, ~7 N at most;
  // the old cut-off jumped by ~1.5 kN (½ · ½ρ C_d D U² · W l at 1.2 m/s).
  std::printf("largest residual change per %.0e m lift across the water line: %.4g N (top at z = %.4f m)\n", dz, worst,
              worst_z);
  EXPECT_LT(worst, 50.0) << "the element residual jumps by " << worst << " N when its top is at z = " << worst_z
                        << " m: a load is cut off at the water line instead of faded";
}

TEST(LineKernels, FixedBandwidthSolveMatchesDense) {
  for (int n : {20, 29, 30, 167}) {
    const int kb = 14;
    BandMatrix A(n, kb, kb);
    Eigen::MatrixXd D = Eigen::MatrixXd::Zero(n, n);
    for (int i = 0; i < n; ++i)
      for (int j = std::max(0, i - kb); j <= std::min(n - 1, i + kb); ++j) {
        const double v = (i == j) ? 20.0 + i : std::sin(1.0 + i * 7.0 + j * 3.0);
        A(i, j) = v;
        D(i, j) = v;
      }
    Eigen::VectorXd b = Eigen::VectorXd::LinSpaced(n, -1.0, 2.0);
    const Eigen::VectorXd x_ref = D.partialPivLu().solve(b);
    ASSERT_EQ(A.factor(), -1);
    Eigen::VectorXd x = b;
    A.solve(x.data());
    const double err = (x - x_ref).cwiseAbs().maxCoeff();
    EXPECT_LT(err, 1e-12) << "n = " << n << ": fixed-bandwidth band solve vs dense LU, max error " << err;
    // Writing an entry of the factors (as a checkpoint restore does) must refresh the kept
    // reciprocal pivots: doubling U(0, 0) halves x_0 and leaves the other unknowns (the backward
    // substitution ends with row 0; L is unchanged).
    BandMatrix B(n, kb, kb);
    B.assign(A);
    B(0, 0) = 2.0 * A(0, 0);
    Eigen::VectorXd y = b;
    B.solve(y.data());
    EXPECT_NEAR(y[0], 0.5 * x[0], 1e-14 * std::abs(x[0])) << "n = " << n << ": a changed pivot was not used";
    EXPECT_LT((y.tail(n - 1) - x.tail(n - 1)).cwiseAbs().maxCoeff(), 1e-15) << "n = " << n;
  }
}

TEST(LineKernels, MultiColumnSolveGivesTheBitsOfSingleSolves) {
  for (int kb : {14, 5}) {  // the fixed-bandwidth path and the general one
    for (int n : {20, 29, 167}) {
      BandMatrix A(n, kb, kb);
      for (int i = 0; i < n; ++i)
        for (int j = std::max(0, i - kb); j <= std::min(n - 1, i + kb); ++j)
          A(i, j) = (i == j) ? 20.0 + i : std::sin(1.0 + i * 7.0 + j * 3.0);
      ASSERT_EQ(A.factor(), -1);
      const int m = 6;
      Eigen::MatrixXd B(n + 3, m);  // leading dimension n + 3 > n
      for (int r = 0; r < m; ++r)
        for (int i = 0; i < n + 3; ++i) B(i, r) = std::cos(0.3 * i + 1.7 * r) + (i == r ? 1.0 : 0.0);
      Eigen::MatrixXd X = B;
      A.solve_many(X.data(), m, static_cast<size_t>(X.rows()));
      int differ = 0;
      for (int r = 0; r < m; ++r) {
        Eigen::VectorXd x = B.col(r).head(n);
        A.solve(x.data());
        for (int i = 0; i < n; ++i) differ += x[i] != X(i, r);
        for (int i = n; i < n + 3; ++i) differ += X(i, r) != B(i, r);  // padding untouched
      }
      EXPECT_EQ(differ, 0) << "kb " << kb << ", n " << n << ": expected the bits of one solve per column, " << differ
                           << " of " << m * (n + 3) << " values differ";
    }
  }
}
