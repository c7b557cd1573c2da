// FE slender-rod statics (EI = 0) against an independent closed-form elastic catenary
// (Irvine 1981, linear-elastic on the unstretched length, weight per unstretched length)
// with a rigid frictionless seabed; observed convergence order under mesh refinement.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <vector>

#include "coral/lines/line_statics.hpp"

using namespace coral;
using namespace coral::lines;

namespace {

/// Closed-form elastic catenary between a lower end (origin) and an upper end at horizontal
/// distance X and height h. Unknowns: horizontal tension H and vertical force V at the upper
/// end. With `seabed`, a laid part L − V/w rests on the seabed through the lower end when V < wL.
struct ElasticCatenary {
  double w, ea, L;
  bool seabed;
  double H = 0, V = 0;

  double laid() const { return (seabed && V < w * L) ? L - V / w : 0.0; }
  /// Offsets of the upper end and their derivatives with respect to (H, V).
  void ends(double h_, double v_, double F[2], double J[2][2]) const {
    const bool touch = seabed && v_ < w * L;
    const double va = touch ? 0.0 : v_ - w * L;   // vertical force at the lower end of the suspended part
    const double ls = touch ? v_ / w : L;          // suspended length
    const double sa = std::sqrt(1 + (va / h_) * (va / h_)), sb = std::sqrt(1 + (v_ / h_) * (v_ / h_));
    // x = (L - ls) + H/w (asinh(V/H) - asinh(va/H)) + H L/EA
    // z = H/w (sb - sa) + (V^2 - va^2) / (2 w EA)
    F[0] = (L - ls) + h_ / w * (std::asinh(v_ / h_) - std::asinh(va / h_)) + h_ * L / ea;
    F[1] = h_ / w * (sb - sa) + (v_ * v_ - va * va) / (2 * w * ea);
    // d/dH of H asinh(v/H) = asinh(v/H) - (v/H)/sqrt(1+(v/H)^2); d/dH of H sqrt(1+(v/H)^2) = 1/sqrt(1+(v/H)^2)
    const double dxa = std::asinh(va / h_) - (va / h_) / sa, dxb = std::asinh(v_ / h_) - (v_ / h_) / sb;
    J[0][0] = (dxb - dxa) / w + L / ea;
    J[1][0] = (1 / sb - 1 / sa) / w;
    // d/dV (va = V - wL or 0): d asinh(v/H)/dv = 1/(H sqrt(1+(v/H)^2))
    const double dva = touch ? 0.0 : 1.0;
    J[0][1] = (touch ? -1.0 / w : 0.0) + (1 / sb - dva / sa) / w;
    J[1][1] = (v_ / h_ / sb - dva * (va / h_) / sa) / w + (v_ - dva * va) / (w * ea);
  }
  void solve(double X, double h) {
    H = 0.2 * w * X;
    V = 0.5 * w * L + 0.5 * w * h;
    for (int it = 0; it < 200; ++it) {
      double F[2], J[2][2];
      ends(H, V, F, J);
      F[0] -= X;
      F[1] -= h;
      if (std::hypot(F[0], F[1]) < 1e-11 * L) return;
      const double det = J[0][0] * J[1][1] - J[0][1] * J[1][0];
      double dH = -(J[1][1] * F[0] - J[0][1] * F[1]) / det, dV = -(-J[1][0] * F[0] + J[0][0] * F[1]) / det;
      const double lim = 0.5 * H;
      if (std::abs(dH) > lim) {
        dV *= lim / std::abs(dH);
        dH = std::copysign(lim, dH);
      }
      H += dH;
      V += dV;
    }
    ADD_FAILURE() << "closed-form catenary did not converge";
  }
  double fairlead_tension() const { return std::hypot(H, V); }
  double anchor_tension() const {
    const double va = (seabed && V < w * L) ? 0.0 : V - w * L;
    return std::hypot(H, va);
  }
};

// MoorDyn chain properties (D 0.252 m, 390 kg/m, EA 1.674e9 N, ρ 1025 kg/m^3).
LineModel chain_line(double X, double depth, double length, int elements, bool seabed, double k) {
  LineModel m;
  m.name = "chain";
  LineType t;
  t.name = "chain";
  t.diameter = 0.252;
  t.mass_per_length = 390.0;
  t.displaced_area = 0.25 * kPi * 0.252 * 0.252;
  t.ea = 1.674e9;
  m.types = {t};
  m.segments = {{0, length, elements}};
  m.end_a = {LineEnd::Kind::kPinned, Vec3(-X, 0, -depth), Vec3::UnitZ(), "anchor"};
  m.end_b = {LineEnd::Kind::kPinned, Vec3(0, 0, 0), Vec3::UnitZ(), "fairlead"};
  if (seabed) {
    m.seabed.enabled = true;
    m.seabed.depth = depth;
    m.seabed.stiffness = k;
  }
  m.build();
  return m;
}

double rel(double a, double b) { return std::abs(a - b) / std::abs(b); }

}  // namespace

TEST(LinesCatenary, SuspendedLineConvergesToClosedForm) {
  // Anchor above the seabed (no contact): smooth solution, the FE converges at a high rate.
  const double X = 700, depth = 200, L = 780;
  const LineType t = chain_line(X, depth, L, 1, false, 0).types[0];
  ElasticCatenary c{t.wet_weight(1025, 9.80665), t.ea, L, false};
  c.solve(X, depth);
  std::vector<double> err;
  std::printf("suspended catenary (X %.0f m, h %.0f m, L %.0f m): T_fair %.2f kN, T_anchor %.2f kN\n", X, depth, L,
              c.fairlead_tension() / 1e3, c.anchor_tension() / 1e3);
  std::printf("  elements  fairlead rel err  anchor rel err  iterations\n");
  StaticOptions opt;
  opt.ei_floor_ratio = 0.0;  // the line is taut everywhere: no numerical EI needed (it would add an O(h²) error)
  for (int n : {2, 4, 8, 16, 32}) {
    const StaticSolution s = solve_statics(chain_line(X, depth, L, n, false, 0), opt);
    const double ef = rel(s.end_b.tension, c.fairlead_tension()), ea = rel(s.end_a.tension, c.anchor_tension());
    std::printf("  %8d  %16.3e  %14.3e  %10d\n", n, ef, ea, s.report.iterations);
    err.push_back(std::max(ef, ea));
  }
  EXPECT_LT(err.back(), 1e-6) << "fine-mesh error " << err.back();
  const double order = std::log2(err[1] / err[2]);
  std::printf("  observed order (4 -> 8 elements): %.2f\n", order);
  EXPECT_GT(order, 3.0) << "observed convergence order";
}

TEST(LinesCatenary, TouchdownLineMatchesClosedFormWithinTenthPercent) {
  // Anchor on a stiff seabed, about 200 m of chain laid.
  const double X = 800, depth = 200, L = 950, k = 1e8;
  const LineType t = chain_line(X, depth, L, 1, true, k).types[0];
  ElasticCatenary c{t.wet_weight(1025, 9.80665), t.ea, L, true};
  c.solve(X, depth);
  std::printf("catenary with touchdown (X %.0f m, h %.0f m, L %.0f m, k %.0e N/m^2): T_fair %.2f kN, T_anchor %.2f kN, "
              "laid %.3f m\n",
              X, depth, L, k, c.fairlead_tension() / 1e3, c.anchor_tension() / 1e3, c.laid());
  std::printf("  elements  fairlead rel err  anchor rel err  laid rel err  iterations  load steps\n");
  std::vector<double> ef, ea, el;
  const std::vector<int> meshes = {10, 20, 40, 80, 160};
  for (int n : meshes) {
    const StaticSolution s = solve_statics(chain_line(X, depth, L, n, true, k));
    ef.push_back(rel(s.end_b.tension, c.fairlead_tension()));
    ea.push_back(rel(s.end_a.tension, c.anchor_tension()));
    el.push_back(rel(s.laid_length, c.laid()));
    std::printf("  %8d  %16.3e  %14.3e  %12.3e  %10d  %10d\n", n, ef.back(), ea.back(), el.back(), s.report.iterations,
                s.report.load_steps);
  }
  EXPECT_LT(ef.back(), 1e-3);
  EXPECT_LT(ea.back(), 1e-3);
  EXPECT_LT(el.back(), 1e-3);
  for (size_t i = 1; i < meshes.size(); ++i)
    std::printf("  order %d -> %d: fairlead %.2f, anchor %.2f, laid %.2f\n", meshes[i - 1], meshes[i],
                std::log2(ef[i - 1] / ef[i]), std::log2(ea[i - 1] / ea[i]), std::log2(el[i - 1] / el[i]));
  // The curvature jumps at touchdown, so convergence is not monotone; over 4 halvings it must gain > 100x.
  EXPECT_LT(ef.back(), 1e-2 * ef.front()) << "fairlead error must decrease with refinement";
  EXPECT_LT(ea.back(), 1e-2 * ea.front()) << "anchor error must decrease with refinement";
  std::printf("  mean order 10 -> 160: fairlead %.2f, anchor %.2f, laid %.2f\n", std::log2(ef.front() / ef.back()) / 4,
              std::log2(ea.front() / ea.back()) / 4, std::log2(el.front() / el.back()) / 4);
}

TEST(LinesCatenary, GarrettStretchLawDiffersAtSecondOrderInStrain) {
  // Garrett's ½(r'·r' − 1) = λ/EA is Hooke's law to first order in the strain ε; the
  // fairlead tension differs from the elastic catenary by O(ε) relative (ε ~ 1e-3 here).
  const double X = 700, depth = 200, L = 780;
  const LineModel m = chain_line(X, depth, L, 32, false, 0);
  ElasticCatenary c{m.types[0].wet_weight(1025, 9.80665), m.types[0].ea, L, false};
  c.solve(X, depth);
  StaticOptions g;
  g.stretch = StretchLaw::kGarrett;
  const StaticSolution s = solve_statics(m, g);
  const double eps = c.fairlead_tension() / m.types[0].ea;
  const double e = rel(s.end_b.tension, c.fairlead_tension());
  std::printf("Garrett law: fairlead rel. difference %.3e (strain %.3e)\n", e, eps);
  EXPECT_LT(e, 5.0 * eps);
}

TEST(LinesCatenary, MoorDynChainGeometriesAgainstClosedForm) {
  // Geometry of shared/data/mooring/moordyn_chain/WD*_Chain.txt (anchor X, depth, length, segments).
  struct G {
    double X, h, L;
    int n;
  };
  std::printf("MoorDyn chain geometries: closed-form (rigid seabed) vs FE [kN]\n");
  std::printf("  depth | closed fair  anchor | FE k=1e8 fair  anchor (rel err) | FE k=2.52e4 fair  anchor\n");
  for (const G g : {G{400, 50, 410, 41}, G{700, 200, 760, 76}, G{1500, 600, 1700, 170}}) {
    const LineModel stiff = chain_line(g.X, g.h, g.L, g.n, true, 1e8);
    ElasticCatenary c{stiff.types[0].wet_weight(1025, 9.80665), stiff.types[0].ea, g.L, true};
    c.solve(g.X, g.h);
    const StaticSolution a = solve_statics(stiff);
    const StaticSolution b = solve_statics(chain_line(g.X, g.h, g.L, g.n, true, 1e5 * 0.252));
    const double ef = rel(a.end_b.tension, c.fairlead_tension()), ea = rel(a.end_a.tension, c.anchor_tension());
    std::printf("  %5.0f | %11.1f %7.1f | %13.1f %7.1f (%.1e, %.1e) | %16.1f %7.1f\n", g.h, c.fairlead_tension() / 1e3,
                c.anchor_tension() / 1e3, a.end_b.tension / 1e3, a.end_a.tension / 1e3, ef, ea, b.end_b.tension / 1e3,
                b.end_a.tension / 1e3);
    EXPECT_LT(ef, 1e-3);
    EXPECT_LT(ea, 1e-3);
  }
}
