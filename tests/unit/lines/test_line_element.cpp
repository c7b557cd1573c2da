// Element and system level checks of the FE slender-rod line: shape functions, the
// consistent tangent against finite differences, simple exact solutions.
#include <gtest/gtest.h>

#include <cmath>
#include <iostream>

#include "coral/lines/line_statics.hpp"
#include "jacobian_check.hpp"

using namespace coral;
using namespace coral::lines;

namespace {

LineModel test_line(bool seabed, bool current, double ei, int elements = 6) {
  LineModel m;
  m.name = "test";
  LineType t;
  t.name = "chain";
  t.diameter = 0.2;
  t.mass_per_length = 300.0;
  t.displaced_area = 0.25 * kPi * 0.2 * 0.2;
  t.ea = 1.0e9;
  t.ei = ei;
  t.cd = 1.2;
  t.cd_axial = 0.4;
  m.types = {t};
  m.segments = {{0, 300.0, elements}};
  m.end_a.position = Vec3(-250.0, 0.0, -100.0);
  m.end_a.label = "anchor";
  m.end_b.position = Vec3(0.0, 0.0, 0.0);
  m.end_b.label = "fairlead";
  if (seabed) {
    m.seabed.enabled = true;
    m.seabed.depth = 100.0;
    m.seabed.stiffness = 1e5;
    m.seabed.friction = 0.5;
    m.seabed.friction_length = 0.5;
  }
  if (current) {
    m.current.heading_rad = 0.3;
    m.current.depth = {0.0, 40.0, 100.0};
    m.current.speed = {1.5, 0.8, 0.2};
  }
  m.build();
  return m;
}

/// A perturbed state: catenary start plus smooth offsets (so λ, r' and contact are all generic).
VecX perturbed(const LineModel& m, double amp) {
  VecX y = catenary_start(m, StretchLaw::kHookean);
  for (int i = 0; i < y.size(); ++i) y[i] += amp * std::sin(0.37 * i + 0.1) * (i % 8 < 3 ? 1.0 : (i % 8 < 6 ? 0.01 : 1e3));
  return y;
}

}  // namespace

TEST(LineElement, HermiteShapeFunctionsInterpolateNodalValues) {
  const double L = 7.0;
  const ElementShape a = ElementShape::at(0.0, L), b = ElementShape::at(1.0, L);
  EXPECT_NEAR(a.c0[0], 1.0, 1e-15);
  EXPECT_NEAR(a.c1[1], 1.0, 1e-15);
  EXPECT_NEAR(b.c0[2], 1.0, 1e-15);
  EXPECT_NEAR(b.c1[3], 1.0, 1e-15);
  EXPECT_NEAR(a.p[0] + a.p[1] + a.p[2], 1.0, 1e-15);
  // A cubic r(s) = s^3 is reproduced exactly at the middle.
  const ElementShape m = ElementShape::at(0.5, L);
  const double r = m.c0[0] * 0 + m.c0[1] * 0 + m.c0[2] * L * L * L + m.c0[3] * 3 * L * L;
  EXPECT_NEAR(r, std::pow(0.5 * L, 3), 1e-12);
  const double r2 = m.c2[2] * L * L * L + m.c2[3] * 3 * L * L;
  EXPECT_NEAR(r2, 6 * 0.5 * L, 1e-11);
}

TEST(LineElement, ConsistentTangentMatchesFiniteDifferences) {
  double worst_all = 0.0;
  int in_contact = 0;
  for (StretchLaw law : {StretchLaw::kHookean, StretchLaw::kGarrett}) {
    for (double ei : {0.0, 2.0e5}) {
      const LineModel m = test_line(true, true, ei);
      const VecX y = perturbed(m, 0.3);
      VecX yref = y;
      for (int i = 0; i < y.size(); ++i) yref[i] -= 0.2 * std::cos(0.11 * i) * (i % 8 < 3 ? 1.0 : 0.0);
      StaticLoadOptions opt;
      opt.stretch = law;
      opt.load_factor = 0.8;
      opt.ei_floor = 10.0;
      for (int e = 0; e < m.element_count(); ++e) {
        Vec15 R;
        Mat15 K;
        Eigen::VectorXd ye = y.segment<15>(8 * e), yr = yref.segment<15>(8 * e);
        element_statics(m, e, ye.data(), yr.data(), opt, R, &K);
        auto res = [&](const Eigen::VectorXd& x, Eigen::VectorXd& out) {
          Vec15 Rx;
          element_statics(m, e, x.data(), yr.data(), opt, Rx, nullptr);
          out = Rx;
        };
        Eigen::VectorXd typical(15);
        for (int i = 0; i < 15; ++i) typical[i] = (i == 6 || i == 7 || i == 14) ? 1e5 : 1.0;
        const auto chk = test::check_jacobian(res, ye, K, typical, 1e-6);
        worst_all = std::max(worst_all, chk.max_error);
        if (m.seabed.penetration(Vec3(ye.segment<3>(0))) > 0.0) ++in_contact;
        EXPECT_LT(chk.max_error, 1e-6) << "law " << to_string(law) << " EI " << ei << " element " << e << ": "
                                       << chk.str();
      }
    }
  }
  std::cout << "element tangent vs finite differences: worst column error " << worst_all << " (" << in_contact
            << " element checks with the first node in seabed contact)\n";
  EXPECT_GT(in_contact, 0) << "the check must exercise seabed contact and friction";
}

TEST(LineSystem, AssembledTangentMatchesFiniteDifferences) {
  const LineModel m = test_line(true, true, 1e4, 5);
  StaticOptions so;
  StaticSystem sys(m, so);
  VecX y = perturbed(m, 0.2);
  sys.apply_constraints(y);
  sys.set_reference(catenary_start(m, StretchLaw::kHookean));
  VecX R(y.size());
  sys.evaluate(y, 1.0, R, &sys.pattern());
  const Eigen::MatrixXd K = Eigen::MatrixXd(sys.pattern());
  auto res = [&](const Eigen::VectorXd& x, Eigen::VectorXd& out) {
    VecX xc = x;
    sys.evaluate(xc, 1.0, out, nullptr);
  };
  Eigen::VectorXd typical = Eigen::VectorXd::Ones(y.size());
  for (int i = 0; i < m.node_count(); ++i) typical[LineModel::lambda_index(i)] = 1e5;
  for (int e = 0; e < m.element_count(); ++e) typical[LineModel::mid_lambda_index(e)] = 1e5;
  // Constrained columns are identity in K but the residual there does not depend on them: skip by
  // comparing only free columns.
  const auto chk = test::check_jacobian(res, y, K, typical, 1e-6);
  // Constrained columns: K has the identity, FD has zero -> error 1 there; check the free ones.
  Eigen::MatrixXd Kf = K;
  double worst = 0.0;
  {
    VecX rp, rm, yp = y;
    for (int j = 0; j < y.size(); ++j) {
      if (sys.constrained()[static_cast<size_t>(j)]) continue;
      const double h = 1e-6 * std::max(std::abs(y[j]), typical[j]);
      yp[j] = y[j] + h;
      res(yp, rp);
      yp[j] = y[j] - h;
      res(yp, rm);
      yp[j] = y[j];
      const Eigen::VectorXd col = (rp - rm) / (2 * h);
      const double d = std::max(Kf.col(j).cwiseAbs().maxCoeff(), col.cwiseAbs().maxCoeff());
      worst = std::max(worst, (col - Kf.col(j)).cwiseAbs().maxCoeff() / d);
    }
  }
  std::cout << "assembled tangent vs finite differences: worst free-column error " << worst << "\n";
  EXPECT_LT(worst, 1e-6) << "assembled tangent vs finite differences (free columns); full check: " << chk.str();
}

TEST(LineStatics, WeightlessTautLineHasUniformTension) {
  LineModel m;
  m.name = "taut";
  LineType t;
  t.name = "wire";
  t.diameter = 0.1;
  t.mass_per_length = 0.0;
  t.displaced_area = 0.0;
  t.ea = 1.0e8;
  m.types = {t};
  m.segments = {{0, 100.0, 4}};
  m.end_a.position = Vec3(0, 0, -50);
  m.end_b.position = Vec3(60.0, 0, 30.1);  // chord 100.1
  m.build();
  const StaticSolution s = solve_statics(m);
  const double chord = (m.end_b.position - m.end_a.position).norm();
  const double expected = t.ea * (chord / 100.0 - 1.0);
  EXPECT_NEAR(s.end_a.tension, expected, 1e-6 * expected) << "expected " << expected;
  EXPECT_NEAR(s.end_b.tension, expected, 1e-6 * expected);
  EXPECT_NEAR(tension_at(m, s.y, 37.0), expected, 1e-6 * expected);
  EXPECT_LE(s.report.iterations, 10);
}

TEST(LineStatics, TooShortLineIsAnInputErrorNamingTheLine) {
  LineModel m = test_line(false, false, 0.0);
  m.end_b.position = Vec3(200.0, 0.0, 0.0);  // chord ~ 472 m > 300 m + stretch
  m.build();
  try {
    solve_statics(m);
    FAIL() << "expected InputError";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("line 'test' is too short"), std::string::npos) << e.what();
  }
}

TEST(LineModel, AnchorBelowSeabedIsRejectedAboveIsValid) {
  LineModel m = test_line(true, false, 0.0);
  m.end_a.position.z() = -100.5;
  EXPECT_THROW(m.build(), InputError);
  m.end_a.position.z() = -80.0;  // pile top / mid-water point
  EXPECT_NO_THROW(m.build());
  const StaticSolution s = solve_statics(m);
  EXPECT_TRUE(s.report.converged);
  EXPECT_GT(s.end_a.tension, 0.0);
}
