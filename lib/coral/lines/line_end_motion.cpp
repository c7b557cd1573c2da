/// EndMotion: prescribed end displacement histories (harmonic with a C² ramp, or a spline of a record).
#include <algorithm>
#include <cmath>
#include <fstream>
#include <sstream>

#include "coral/core/error.hpp"
#include "coral/lines/line_dynamics.hpp"

namespace coral::lines {

namespace {

/// C² smoothstep 10x³ − 15x⁴ + 6x⁵ on [0, 1].
double smoothstep(double x) {
  if (x <= 0.0) return 0.0;
  if (x >= 1.0) return 1.0;
  return x * x * x * (10.0 + x * (-15.0 + 6.0 * x));
}

}  // namespace

// ---------------------------------------------------------------- EndMotion

EndMotion EndMotion::harmonic(const Vec3& amplitude, double period, double ramp_s) {
  if (!(period > 0.0)) throw InputError({"--motion", 0, "period"}, "must be > 0 s (got " + std::to_string(period) + ")");
  EndMotion m;
  m.amplitude_ = amplitude;
  m.omega_ = 2.0 * kPi / period;
  m.ramp_ = std::max(ramp_s, 0.0);
  return m;
}

EndMotion EndMotion::series(std::vector<double> t, std::vector<Vec3> d) {
  if (t.size() < 2 || t.size() != d.size())
    throw InputError({"motion series", 0, ""}, "needs at least two (time, displacement) rows");
  for (size_t i = 1; i < t.size(); ++i)
    if (!(t[i] > t[i - 1]))
      throw InputError({"motion series", static_cast<int>(i + 1), "time"}, "times must increase strictly");
  EndMotion m;
  m.times_ = std::move(t);
  m.values_ = std::move(d);
  // Natural cubic spline: h_{i-1} M_{i-1} + 2 (h_{i-1} + h_i) M_i + h_i M_{i+1} = 6 (Δ_i − Δ_{i-1}), M_0 = M_n = 0.
  const size_t n = m.times_.size();
  m.second_.assign(n, Vec3::Zero());
  std::vector<double> c(n, 0.0);
  std::vector<Vec3> rhs(n, Vec3::Zero());
  for (size_t i = 1; i + 1 < n; ++i) {
    const double h0 = m.times_[i] - m.times_[i - 1], h1 = m.times_[i + 1] - m.times_[i];
    const Vec3 r = 6.0 * ((m.values_[i + 1] - m.values_[i]) / h1 - (m.values_[i] - m.values_[i - 1]) / h0);
    const double diag = 2.0 * (h0 + h1) - h0 * c[i - 1];
    c[i] = h1 / diag;
    rhs[i] = (r - h0 * rhs[i - 1]) / diag;
  }
  for (size_t i = n - 2; i >= 1; --i) {
    m.second_[i] = rhs[i] - c[i] * m.second_[i + 1];
    if (i == 1) break;
  }
  return m;
}

EndMotion EndMotion::read(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw InputError({path, 0, ""}, "cannot open the motion file");
  std::vector<double> t;
  std::vector<Vec3> d;
  int line_no = 0;
  for (std::string line; std::getline(in, line);) {
    ++line_no;
    const size_t first = line.find_first_not_of(" \t\r");
    if (first == std::string::npos || line[first] == '#' || line[first] == '!') continue;
    std::istringstream is(line);
    double v[4];
    for (double& x : v)
      if (!(is >> x)) throw InputError({path, line_no, ""}, "expected: time x y z (4 numbers or more)");
    if (!t.empty() && !(v[0] > t.back()))
      throw InputError({path, line_no, "time"}, "times must increase strictly");
    t.push_back(v[0]);
    d.emplace_back(v[1], v[2], v[3]);
  }
  if (t.size() < 2) throw InputError({path, line_no, ""}, "needs at least two rows");
  return series(std::move(t), std::move(d));
}

bool EndMotion::kinematics(double t, Vec3& d, Vec3& v, Vec3& a) const {
  d = displacement(t);
  v.setZero();
  a.setZero();
  if (!times_.empty()) {
    if (t < times_.front() || t > times_.back()) return true;  // held: at rest
    const size_t j = std::clamp(static_cast<size_t>(std::upper_bound(times_.begin(), times_.end(), t) - times_.begin()),
                                size_t{1}, times_.size() - 1);
    const double h = times_[j] - times_[j - 1], A = (times_[j] - t) / h, B = 1.0 - A;
    const Vec3 &M0 = second_[j - 1], &M1 = second_[j];
    v = (values_[j] - values_[j - 1]) / h + h * ((3.0 * B * B - 1.0) * M1 - (3.0 * A * A - 1.0) * M0) / 6.0;
    a = A * M0 + B * M1;
    return true;
  }
  const double sn = std::sin(omega_ * t), cs = std::cos(omega_ * t);
  double s = t >= 0.0 ? 1.0 : 0.0, s1 = 0.0, s2 = 0.0;
  if (ramp_ > 0.0) {
    const double x = t / ramp_;
    s = smoothstep(x);
    if (x > 0.0 && x < 1.0) {
      s1 = 30.0 * x * x * (1.0 - x) * (1.0 - x) / ramp_;
      s2 = 60.0 * x * (1.0 - x) * (1.0 - 2.0 * x) / (ramp_ * ramp_);
    }
  }
  v = (s1 * sn + s * omega_ * cs) * amplitude_;
  a = (s2 * sn + 2.0 * s1 * omega_ * cs - s * omega_ * omega_ * sn) * amplitude_;
  return true;
}

Vec3 EndMotion::displacement(double t) const {
  if (times_.empty()) {
    const double ramp = ramp_ > 0.0 ? smoothstep(t / ramp_) : (t >= 0.0 ? 1.0 : 0.0);
    return ramp * std::sin(omega_ * t) * amplitude_;
  }
  if (t <= times_.front()) return values_.front();
  if (t >= times_.back()) return values_.back();
  const auto it = std::upper_bound(times_.begin(), times_.end(), t);
  const size_t j = static_cast<size_t>(it - times_.begin());
  const double h = times_[j] - times_[j - 1], A = (times_[j] - t) / h, B = 1.0 - A;
  return A * values_[j - 1] + B * values_[j] +
         h * h / 6.0 * ((A * A * A - A) * second_[j - 1] + (B * B * B - B) * second_[j]);
}

}  // namespace coral::lines
