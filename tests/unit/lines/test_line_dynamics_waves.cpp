// Wave loads on lines: a vertical taut line in a regular long wave carries the Morison load of the
// analytic Airy kinematics (env::AiryWave, an independent implementation of the kinematics), and a
// wave field of zero amplitude leaves a still-water run unchanged.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "coral/env/airy.hpp"
#include "coral/lines/line_dynamics.hpp"

using namespace coral;
using namespace coral::lines;

namespace {

constexpr double kDepth = 50.0, kHeight = 2.0, kPeriod = 12.0, kRampTime = 24.0;

/// The Airy field switched on smoothly over kRampTime (quasi-static response of the taut line).
class RampedWave final : public WaveField {
 public:
  explicit RampedWave(const AiryWaveField& w) : w_(w) {}
  void kinematics(const Vec3& p, double t, Vec3& u, Vec3& du) const override {
    w_.kinematics(p, t, u, du);
    const double x = std::clamp(t / kRampTime, 0.0, 1.0), s = x * x * x * (10.0 + x * (-15.0 + 6.0 * x));
    u *= s;
    du *= s;
  }
  static double ramp(double t) {
    const double x = std::clamp(t / kRampTime, 0.0, 1.0);
    return x * x * x * (10.0 + x * (-15.0 + 6.0 * x));
  }

 private:
  const AiryWaveField& w_;
};

LineModel taut_vertical_line() {
  LineModel m;
  m.name = "taut";
  LineType t;
  t.name = "rod";
  t.diameter = 0.1;
  t.mass_per_length = 20.0;
  t.displaced_area = 0.25 * kPi * 0.01;
  t.ea = 5e8;
  t.cd = 1.2;
  t.ca = 1.0;
  m.types = {t};
  const double chord = 48.0;
  m.segments = {{0, chord / (1.0 + 2e6 / t.ea), 12}};  // ≈ 2 MN pretension
  m.end_a = {LineEnd::Kind::kPinned, Vec3(0.0, 0.0, -kDepth + 1.0), Vec3::UnitZ(), "bottom"};
  m.end_b = {LineEnd::Kind::kPinned, Vec3(0.0, 0.0, -kDepth + 1.0 + chord), Vec3::UnitZ(), "top"};
  m.build();
  return m;
}

/// Morison load per length of the analytic kinematics on a line at rest at height z [N/m] (x component).
double analytic_load_x(const env::AiryWave& w, double a, double z, double t, const LineType& ty) {
  const env::AiryKinematics k = w.at(Vec3(0.0, 0.0, z));
  const Complex e = a * std::exp(Complex(0.0, w.omega() * t));
  const double u = std::real(k.velocity[0] * e), du = std::real(k.acceleration[0] * e);
  const double rho = 1025.0;
  // Vertical line: the normal plane is horizontal; v = 0 along y.
  return 0.5 * rho * ty.cd * ty.diameter * std::abs(u) * u + rho * ty.displaced_area * (1.0 + ty.ca) * du;
}

}  // namespace

TEST(LineDynamicsWaves, VerticalTautLineCarriesTheAiryMorisonLoad) {
  const LineModel m = taut_vertical_line();
  const StaticSolution st = solve_statics(m);
  DynamicOptions opt;
  opt.dt = 0.05;
  opt.tolerance = 1e-7;  // ≈ 1 mN on a line of 2 MN tension
  LineDynamics dyn(m, st.y, opt);
  const AiryWaveField field = AiryWaveField::regular(kHeight, kPeriod, 0.0, kDepth);
  const RampedWave ramped(field);
  dyn.set_wave_field(&ramped);
  const env::AiryWave ref(2.0 * kPi / kPeriod, 0.0, kDepth, kStandardGravity, 1025.0);
  const LineType& ty = m.types[0];
  double worst_local = 0.0, worst_total = 0.0, scale_local = 0.0, scale_total = 0.0, worst_speed = 0.0;
  const int steps = static_cast<int>(std::lround(3.0 * kPeriod / opt.dt));
  for (int k = 1; k <= steps; ++k) {
    dyn.step(m.end_b.position);
    const double t = dyn.time();
    if (t < kRampTime + 1e-9) continue;
    // (1) Load per length at points along the line vs the analytic kinematics at the line's position.
    for (double s : {2.0, 11.3, 24.0, 37.7, 46.0}) {
      const Vec3 r = position_at(m, dyn.y(), s);
      const double f = dyn.morison_load_at(s).x();
      const double fa = analytic_load_x(ref, 0.5 * kHeight, r.z(), t, ty);
      worst_local = std::max(worst_local, std::abs(f - fa));
      scale_local = std::max(scale_local, std::abs(fa));
    }
    // (2) Horizontal support forces = ∫ q ds of the analytic load on the straight line (quasi-static).
    double integral = 0.0;
    const int nq = 200;
    const double z0 = m.end_a.position.z(), z1 = m.end_b.position.z(), h = (z1 - z0) / nq;
    for (int i = 0; i <= nq; ++i) {
      const double wgt = (i == 0 || i == nq) ? 1.0 : (i % 2 ? 4.0 : 2.0);
      integral += wgt * h / 3.0 * analytic_load_x(ref, 0.5 * kHeight, z0 + i * h, t, ty);
    }
    const double supports = dyn.end_a().force.x() + dyn.end_b().force.x();
    worst_total = std::max(worst_total, std::abs(supports - integral));
    scale_total = std::max(scale_total, std::abs(integral));
    for (int i = 0; i < m.node_count(); ++i)
      worst_speed = std::max(worst_speed, dyn.velocity().segment<3>(LineModel::r_index(i)).norm());
  }
  const double umax = 0.5 * kHeight * (2.0 * kPi / kPeriod) / std::tanh(env::wave_number(2.0 * kPi / kPeriod, kDepth) * kDepth);
  std::printf("taut line in a %.0f m / %.0f s wave (depth %.0f m): load per length max |f − f_Airy| = %.3e N/m of %.2f N/m; "
              "support forces vs ∫ f_Airy ds: max difference %.3f N of %.1f N (%.2f %%); line speed %.2e m/s vs "
              "surface particle speed %.2f m/s\n",
              kHeight, kPeriod, kDepth, worst_local, scale_local, worst_total, scale_total,
              100.0 * worst_total / scale_total, worst_speed, umax);
  EXPECT_LT(worst_local, 0.01 * scale_local) << "Morison load per length vs the analytic Airy kinematics";
  EXPECT_LT(worst_total, 0.02 * scale_total) << "support forces vs the integrated analytic Morison load";
  EXPECT_LT(worst_speed, 0.02 * umax);
}

TEST(LineDynamicsWaves, ZeroAmplitudeWaveLeavesStillWaterUnchanged) {
  LineModel m;
  m.name = "catenary";
  LineType t;
  t.name = "wire";
  t.diameter = 0.1;
  t.mass_per_length = 60.0;
  t.displaced_area = 0.25 * kPi * 0.01;
  t.ea = 5e8;
  t.cd = 1.2;
  t.ca = 1.0;
  t.cd_axial = 0.1;
  m.types = {t};
  m.segments = {{0, 200.0, 16}};
  m.end_a = {LineEnd::Kind::kPinned, Vec3(-120.0, 0.0, -100.0), Vec3::UnitZ(), "anchor"};
  m.end_b = {LineEnd::Kind::kPinned, Vec3(0.0, 0.0, -5.0), Vec3::UnitZ(), "fairlead"};
  m.seabed.enabled = true;
  m.seabed.depth = 100.0;
  m.seabed.stiffness = 1e4;
  m.seabed.damping = 1e3;
  m.current.heading_rad = 0.3;
  m.current.depth = {0.0, 100.0};
  m.current.speed = {0.8, 0.2};
  m.build();
  const StaticSolution st = solve_statics(m);
  DynamicOptions opt;
  opt.dt = 0.1;
  LineDynamics still(m, st.y, opt), calm(m, st.y, opt);
  const AiryWaveField zero = AiryWaveField::regular(0.0, 10.0, 0.5, 100.0);
  calm.set_wave_field(&zero);
  double worst = 0.0, scale = 0.0;
  for (int k = 1; k <= 300; ++k) {
    const double x = 0.25 * (1.0 - std::cos(0.5 * 0.1 * k));
    const Vec3 p = m.end_b.position + Vec3(3.0 * x * x, 0.0, x);
    still.step(p);
    calm.step(p);
    worst = std::max(worst, (still.end_b().force - calm.end_b().force).norm());
    scale = std::max(scale, still.end_b().tension);
  }
  std::printf("zero-amplitude wave vs still water: max fairlead force difference %.3e N of %.3e N\n", worst, scale);
  EXPECT_LE(worst, 1e-9 * scale);
}
