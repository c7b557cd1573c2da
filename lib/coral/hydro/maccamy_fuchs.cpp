#include "coral/hydro/maccamy_fuchs.hpp"

#include <boost/math/special_functions/bessel.hpp>
#include <boost/math/special_functions/bessel_prime.hpp>
#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <vector>

#include "coral/env/airy.hpp"

namespace coral::hydro {

namespace {

void check_ka(double ka) {
  if (!(ka > 0) || !std::isfinite(ka)) throw std::invalid_argument("MacCamy-Fuchs: ka must be finite and > 0");
}

/// H_m^(2)'(x) = J_m'(x) - i Y_m'(x).
Complex hankel2_prime(int m, double x) {
  return {boost::math::cyl_bessel_j_prime(m, x), -boost::math::cyl_neumann_prime(m, x)};
}

}  // namespace

Complex maccamy_fuchs_coefficient(double ka) {
  check_ka(ka);
  return 4.0 / (ka * hankel2_prime(1, ka));
}

double maccamy_fuchs_inertia_coefficient(double ka) {
  check_ka(ka);
  return 4.0 / (kPi * ka * ka * std::abs(hankel2_prime(1, ka)));
}

double maccamy_fuchs_phase_lag(double ka) {
  check_ka(ka);
  return std::atan2(boost::math::cyl_bessel_j_prime(1, ka), boost::math::cyl_neumann_prime(1, ka));
}

double maccamy_fuchs_drift_cross_section(double ka) {
  check_ka(ka);
  // partial waves decay like (ka/2)^{2m}/m!^2 once m > ka: stop well past that
  const int n_max = static_cast<int>(std::ceil(ka + 12.0 + 3.0 * std::cbrt(ka)));
  std::vector<Complex> c(static_cast<size_t>(n_max) + 2);
  for (int m = 0; m <= n_max + 1; ++m) {
    const double jp = boost::math::cyl_bessel_j_prime(m, ka);
    c[static_cast<size_t>(m)] = -jp / hankel2_prime(m, ka);
  }
  double s = 0.0;
  for (int n = -n_max; n <= n_max; ++n) {
    const Complex a = c[static_cast<size_t>(std::abs(n))], b = c[static_cast<size_t>(std::abs(n + 1))];
    s += std::norm(a) - (a * std::conj(b)).real();
  }
  return 4.0 * s;
}

DepthIntegrals depth_integrals(double k, double depth, double z1, double z2) {
  if (!(z1 <= z2) || z2 > 1e-12) throw std::invalid_argument("depth_integrals: need z1 <= z2 <= 0");
  const bool deep = env::is_infinite_depth(depth);
  const double h = deep ? 0.0 : depth;
  const double norm = deep ? 1.0 : 1.0 / (1.0 + std::exp(-2.0 * k * h));
  // Z = norm (e^{kz} + e^{-k(z+2h)}) (second term absent in deep water)
  auto p = [&](double z) { return std::exp(k * z); };
  auto q = [&](double z) { return deep ? 0.0 : std::exp(-k * (z + 2.0 * h)); };
  DepthIntegrals r;
  r.z = norm / k * ((p(z2) - p(z1)) - (q(z2) - q(z1)));
  auto zp = [&](double z) { return p(z) * (z / k - 1.0 / (k * k)); };   // int z e^{kz}
  auto zq = [&](double z) { return -q(z) * (z / k + 1.0 / (k * k)); };  // int z e^{-k(z+2h)}
  r.zz = norm * ((zp(z2) - zp(z1)) + (zq(z2) - zq(z1)));
  // Z^2 = norm^2 (e^{2kz} + 2 e^{-2kh} + e^{-2k(z+2h)})
  const double cross = deep ? 0.0 : 2.0 * std::exp(-2.0 * k * h) * (z2 - z1);
  r.z2 = norm * norm *
         ((p(z2) * p(z2) - p(z1) * p(z1)) / (2 * k) + cross - (q(z2) * q(z2) - q(z1) * q(z1)) / (2 * k));
  return r;
}

ColumnWave column_wave(const VerticalColumn& c, double z_ref, double omega, double depth, double rho, double g) {
  ColumnWave w;
  w.k = env::wave_number(omega, depth, g);
  const double top = std::min(c.z_top, 0.0);
  if (!(c.z_bottom < top) || !(c.radius > 0)) return w;
  const double k = w.k;
  const DepthIntegrals di = depth_integrals(k, depth, c.z_bottom, top);
  const Complex unit = rho * g * c.radius * maccamy_fuchs_coefficient(k * c.radius);  // per unit length and Z
  w.force = unit * di.z;
  w.moment = unit * (di.zz - z_ref * di.z);
  if (c.z_top >= 0) {  // far-field drift of surface-piercing columns only
    const double cg_over_c = env::group_velocity(omega, depth, g) * k / omega;
    const double full = env::is_infinite_depth(depth) ? -std::max(60.0 / k, -c.z_bottom) : -depth;
    const double fraction =
        depth_integrals(k, depth, std::max(c.z_bottom, full), 0.0).z2 / depth_integrals(k, depth, full, 0.0).z2;
    w.drift = 0.5 * rho * g * cg_over_c * maccamy_fuchs_drift_cross_section(k * c.radius) / k * fraction;
  }
  return w;
}

CVec6 maccamy_fuchs_excitation(const VerticalColumn& c, const ColumnWave& w, const Vec3& ref, double beta) {
  CVec6 f = CVec6::Zero();
  const double cb = std::cos(beta), sb = std::sin(beta);
  const Complex phase = std::exp(Complex(0.0, -w.k * (c.x * cb + c.y * sb)));
  const Complex fh = w.force * phase, mz = w.moment * phase;
  f(0) = fh * cb;
  f(1) = fh * sb;
  // M = r x F with r = (dx, dy, z - z_ref), F = (F_x, F_y, 0)
  f(3) = -mz * sb;
  f(4) = mz * cb;
  f(5) = (c.x - ref.x()) * f(1) - (c.y - ref.y()) * f(0);
  return f;
}

Vec6 maccamy_fuchs_mean_drift(const VerticalColumn& c, const ColumnWave& w, const Vec3& ref, double beta) {
  Vec6 f = Vec6::Zero();
  f(0) = w.drift * std::cos(beta);
  f(1) = w.drift * std::sin(beta);
  f(5) = (c.x - ref.x()) * f(1) - (c.y - ref.y()) * f(0);
  return f;
}

CVec6 maccamy_fuchs_excitation(const VerticalColumn& c, const Vec3& ref, double omega, double beta, double depth,
                               double rho, double g) {
  return maccamy_fuchs_excitation(c, column_wave(c, ref.z(), omega, depth, rho, g), ref, beta);
}

Vec6 maccamy_fuchs_mean_drift(const VerticalColumn& c, const Vec3& ref, double omega, double beta, double depth,
                              double rho, double g) {
  return maccamy_fuchs_mean_drift(c, column_wave(c, ref.z(), omega, depth, rho, g), ref, beta);
}

}  // namespace coral::hydro
