#include "coral/post/derrick_loads.hpp"

#include <fftw3.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

namespace coral::post {

namespace {

fftw_complex* spec_of(void* p) { return static_cast<fftw_complex*>(p); }
fftw_plan plan_of(void* p) { return static_cast<fftw_plan>(p); }

}  // namespace

BandSplitter::BandSplitter(size_t n, double dt, double low_period, double high_period)
    : n_(n), dt_(dt), low_(low_period), high_(high_period) {
  if (n < 4 || !(dt > 0.0) || !(low_period > high_period) || !(high_period > 0.0))
    throw std::invalid_argument("BandSplitter: needs n >= 4, dt > 0 and low_period > high_period > 0");
  real_ = fftw_alloc_real(n);
  fftw_complex* spec = fftw_alloc_complex(n / 2 + 1);
  spec_ = spec;
  fwd_ = fftw_plan_dft_r2c_1d(static_cast<int>(n), real_, spec, FFTW_ESTIMATE);
  inv_ = fftw_plan_dft_c2r_1d(static_cast<int>(n), spec, real_, FFTW_ESTIMATE);
  power_.assign(n / 2 + 1, 0.0);
}

BandSplitter::~BandSplitter() {
  fftw_destroy_plan(plan_of(fwd_));
  fftw_destroy_plan(plan_of(inv_));
  fftw_free(real_);
  fftw_free(spec_of(spec_));
}

Band BandSplitter::band_of(size_t k) const {
  if (k == 0) return Band::low;
  const double period = static_cast<double>(n_) * dt_ / static_cast<double>(k);
  if (period > low_) return Band::low;
  if (period < high_) return Band::high;
  return Band::wave;
}

void BandSplitter::forward(std::span<const double> x) {
  if (x.size() != n_) throw std::invalid_argument("BandSplitter: record length differs from the plan");
  std::copy(x.begin(), x.end(), real_);
  fftw_execute(plan_of(fwd_));
}

void BandSplitter::band(std::span<const double> x, Band b, std::span<double> out) {
  forward(x);
  fftw_complex* s = spec_of(spec_);
  for (size_t k = 0; k <= n_ / 2; ++k)
    if (band_of(k) != b) s[k][0] = s[k][1] = 0.0;
  fftw_execute(plan_of(inv_));  // c2r destroys its input, which is rebuilt on every call
  const double scale = 1.0 / static_cast<double>(n_);
  for (size_t j = 0; j < n_; ++j) out[j] = real_[j] * scale;
}

double BandSplitter::peak_period(std::span<const double> x, Band b) { return peak_period(x, {}, b); }

double BandSplitter::peak_period(std::span<const double> x, std::span<const double> y, Band b) {
  std::fill(power_.begin(), power_.end(), 0.0);
  for (std::span<const double> r : {x, y}) {
    if (r.empty()) continue;
    forward(r);
    const fftw_complex* s = spec_of(spec_);
    for (size_t k = 0; k <= n_ / 2; ++k) power_[k] += s[k][0] * s[k][0] + s[k][1] * s[k][1];
  }
  size_t best = 0;
  for (size_t k = 1; k <= n_ / 2; ++k)
    if (band_of(k) == b && (best == 0 || power_[k] > power_[best])) best = k;
  return best == 0 ? 0.0 : static_cast<double>(n_) * dt_ / static_cast<double>(best);
}

Api4f api4f(double r, double r_h, double theta_max, double period_theta, double z_max, double period_z, double g,
            double x_max, double period_x) {
  Api4f a;
  a.theta_max = theta_max;
  a.z_max = z_max;
  a.period_theta = period_theta;
  a.period_z = period_z;
  const double w2t = period_theta > 0.0 ? std::pow(2.0 * kPi / period_theta, 2) : 0.0;
  const double w2z = period_z > 0.0 ? std::pow(2.0 * kPi / period_z, 2) : 0.0;
  a.horizontal = r * theta_max * w2t + g * std::sin(theta_max);
  a.vertical = z_max * w2z + r_h * theta_max * w2t;
  a.x_max = x_max;
  a.period_x = period_x;
  a.horizontal_with_surge = a.horizontal + (period_x > 0.0 ? x_max * std::pow(2.0 * kPi / period_x, 2) : 0.0);
  return a;
}

void band_maxima(BandSplitter& split, std::span<const double> ax, std::span<const double> ay,
                 std::span<const double> az, PointAccelerations& out) {
  const size_t n = split.size();
  out.coupled_horizontal = out.coupled_vertical = 0.0;
  for (size_t j = 0; j < n; ++j) {
    out.coupled_horizontal = std::max(out.coupled_horizontal, std::hypot(ax[j], ay[j]));
    out.coupled_vertical = std::max(out.coupled_vertical, std::abs(az[j]));
  }
  std::vector<double> bx(n), by(n), bz(n);
  out.revised_horizontal = out.revised_vertical = 0.0;
  for (int b = 0; b < 3; ++b) {
    split.band(ax, static_cast<Band>(b), bx);
    split.band(ay, static_cast<Band>(b), by);
    split.band(az, static_cast<Band>(b), bz);
    double h = 0.0, v = 0.0;
    for (size_t j = 0; j < n; ++j) {
      h = std::max(h, std::hypot(bx[j], by[j]));
      v = std::max(v, std::abs(bz[j]));
    }
    out.band_horizontal[static_cast<size_t>(b)] = h;
    out.band_vertical[static_cast<size_t>(b)] = v;
    out.revised_horizontal += h;
    out.revised_vertical += v;
  }
}

WaveMotion wave_motion(BandSplitter& split, std::span<const double> roll, std::span<const double> pitch,
                       std::span<const double> heave, std::span<const double> surge,
                       std::span<const double> sway) {
  const size_t n = split.size();
  std::vector<double> r(n), p(n), z(n);
  split.band(roll, Band::wave, r);
  split.band(pitch, Band::wave, p);
  split.band(heave, Band::wave, z);
  WaveMotion m;
  for (size_t j = 0; j < n; ++j) {
    m.theta_max = std::max(m.theta_max, std::hypot(r[j], p[j]));
    m.z_max = std::max(m.z_max, std::abs(z[j]));
  }
  m.period_theta = split.peak_period(roll, pitch, Band::wave);
  m.period_z = split.peak_period(heave, Band::wave);
  if (surge.size() == n && sway.size() == n) {
    split.band(surge, Band::wave, r);
    split.band(sway, Band::wave, p);
    for (size_t j = 0; j < n; ++j) m.x_max = std::max(m.x_max, std::hypot(r[j], p[j]));
    m.period_x = split.peak_period(surge, sway, Band::wave);
  }
  return m;
}

BandStatistics band_statistics(BandSplitter& split, std::span<const double> x, std::span<const double> y) {
  const size_t n = split.size();
  BandStatistics st;
  std::vector<double> bx(n), by(n);
  for (int b = 0; b < 3; ++b) {
    const Band band = static_cast<Band>(b);
    split.band(x, band, bx);
    if (y.size() == n) split.band(y, band, by);
    double mx = 0.0, my = 0.0;  // the low band holds the mean (k = 0): RMS about the mean
    if (band == Band::low)
      for (size_t j = 0; j < n; ++j) {
        mx += bx[j] / static_cast<double>(n);
        my += y.size() == n ? by[j] / static_cast<double>(n) : 0.0;
      }
    double s2 = 0.0;
    for (size_t j = 0; j < n; ++j)
      s2 += (bx[j] - mx) * (bx[j] - mx) + (y.size() == n ? (by[j] - my) * (by[j] - my) : 0.0);
    st.rms[static_cast<size_t>(b)] = std::sqrt(s2 / static_cast<double>(n));
    st.peak_period[static_cast<size_t>(b)] = y.size() == n ? split.peak_period(x, y, band) : split.peak_period(x, band);
  }
  return st;
}

void add_dry_body_loads(const DryBodyKinematics& k, const Vec3& p, const Vec6& wind_p, const Mat3& hull, double g,
                        LoadBreakdown& out) {
  const Vec3 lever = k.cog - p;
  const Mat3 inertia = k.rotation * k.inertia_body * k.rotation.transpose();
  const Vec3 f_in = -k.mass * k.acceleration;
  const Vec3 m_in = -(lever.cross(k.mass * k.acceleration) + inertia * k.angular_acceleration +
                      k.angular_velocity.cross(inertia * k.angular_velocity));
  const Vec3 f_g(0.0, 0.0, -k.mass * g);
  const Vec3 m_g = lever.cross(f_g);
  const Mat3 to_deck = hull.transpose();
  Vec6 in, gr, wi;
  in << to_deck * f_in, to_deck * m_in;
  gr << to_deck * f_g, to_deck * m_g;
  wi << to_deck * wind_p.head<3>(), to_deck * wind_p.tail<3>();
  out.inertia += in;
  out.gravity += gr;
  out.wind += wi;
  out.total += in + gr + wi;
}

const std::array<const char*, BreakdownMaxima::kQuantities>& BreakdownMaxima::names() {
  static const std::array<const char*, kQuantities> n{"fx", "fy", "fz", "mx", "my", "mz", "f_horizontal",
                                                      "m_overturning"};
  return n;
}

BreakdownMaxima breakdown_maxima(std::span<const LoadBreakdown> record) {
  BreakdownMaxima m;
  auto quantity = [](const Vec6& v, int q) {
    if (q < 6) return std::abs(v[q]);
    if (q == 6) return std::hypot(v[0], v[1]);
    return std::hypot(v[3], v[4]);
  };
  for (const auto& r : record)
    for (int q = 0; q < BreakdownMaxima::kQuantities; ++q) {
      const auto i = static_cast<size_t>(q);
      m.inertia[i] = std::max(m.inertia[i], quantity(r.inertia, q));
      m.gravity[i] = std::max(m.gravity[i], quantity(r.gravity, q));
      m.wind[i] = std::max(m.wind[i], quantity(r.wind, q));
      m.total[i] = std::max(m.total[i], quantity(r.total, q));
    }
  for (size_t i = 0; i < m.sum.size(); ++i) {
    m.sum[i] = m.inertia[i] + m.gravity[i] + m.wind[i];
    m.ratio[i] = m.sum[i] > 0.0 ? m.total[i] / m.sum[i] : 0.0;
  }
  return m;
}

FootingDemand footing_demand(const std::vector<std::vector<double>>& fx, const std::vector<std::vector<double>>& fy,
                             const std::vector<std::vector<double>>& fz, int slip_axis) {
  FootingDemand d;
  for (size_t f = 0; f < fx.size(); ++f) {
    const auto& along = slip_axis == 0 ? fx[f] : fy[f];
    const auto& across = slip_axis == 0 ? fy[f] : fx[f];
    for (size_t j = 0; j < along.size(); ++j) {
      if (std::abs(along[j]) > d.slip) d.slip = std::abs(along[j]), d.slip_at = static_cast<int>(f);
      if (std::abs(across[j]) > d.shear) d.shear = std::abs(across[j]), d.shear_at = static_cast<int>(f);
      if (-fz[f][j] > d.uplift) d.uplift = -fz[f][j], d.uplift_at = static_cast<int>(f);
    }
  }
  return d;
}

BoltCheck bolt_check(const FootingDemand& d, double pretension, double friction, int n_b, int n_v, double r_t,
                     double r_v, double weight_share) {
  constexpr double kInf = std::numeric_limits<double>::infinity();
  BoltCheck c;
  c.pretension = pretension;
  c.friction = friction;
  c.slip_capacity = friction * (n_b * pretension + weight_share);
  c.slip_sf = d.slip > 0.0 ? c.slip_capacity / d.slip : kInf;
  c.shear_capacity = n_v * r_v;
  c.shear_sf = d.shear > 0.0 ? c.shear_capacity / d.shear : kInf;
  c.tension_per_bolt = d.uplift / n_b;
  c.tensile_capacity = r_t - pretension;
  c.tensile_sf = c.tension_per_bolt > 0.0 ? c.tensile_capacity / c.tension_per_bolt : kInf;
  c.below_one = c.slip_sf < 1.0 || c.shear_sf < 1.0 || c.tensile_sf < 1.0;
  return c;
}

}  // namespace coral::post
