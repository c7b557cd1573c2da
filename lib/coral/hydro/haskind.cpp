#include "coral/hydro/haskind.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "coral/env/airy.hpp"
#include "coral/hydro/hydro_database.hpp"

namespace coral::hydro {

std::string to_string(HeadingSymmetry s) {
  switch (s) {
    case HeadingSymmetry::kNone: return "none";
    case HeadingSymmetry::kXzPlane: return "xz";
    case HeadingSymmetry::kAxisymmetric: return "axisymmetric";
  }
  return "none";
}

HeadingSymmetry parse_heading_symmetry(std::string_view s) {
  if (s == "none") return HeadingSymmetry::kNone;
  if (s == "xz") return HeadingSymmetry::kXzPlane;
  if (s == "axisymmetric") return HeadingSymmetry::kAxisymmetric;
  throw std::invalid_argument("heading symmetry must be none, xz or axisymmetric (got '" + std::string(s) + "')");
}

namespace {

double wrap360(double b) {
  double w = std::fmod(b, 360.0);
  if (w < 0) w += 360.0;
  if (w >= 360.0 - 1e-9) w = 0.0;
  return w;
}

/// X at heading beta0 rotated by angle d [rad] about z (axisymmetric body).
CVecX rotate(const CVecX& x, double d) {
  CVecX y = x;
  const double c = std::cos(d), s = std::sin(d);
  for (Eigen::Index b = 0; b + 5 < x.size(); b += 6) {
    for (Eigen::Index o : {Eigen::Index(0), Eigen::Index(3)}) {
      y(b + o) = c * x(b + o) - s * x(b + o + 1);
      y(b + o + 1) = s * x(b + o) + c * x(b + o + 1);
    }
  }
  return y;
}

}  // namespace

HeadingSamples complete_circle(const HeadingSamples& s, HeadingSymmetry symmetry) {
  if (s.headings_deg.empty() || s.headings_deg.size() != s.x.size())
    throw std::invalid_argument("Haskind: no excitation headings");
  std::vector<std::pair<double, CVecX>> pts;
  auto add = [&](double b, const CVecX& x) {
    const double w = wrap360(b);
    for (const auto& p : pts)
      if (std::abs(p.first - w) < 1e-6 || std::abs(std::abs(p.first - w) - 360.0) < 1e-6) return;
    pts.emplace_back(w, x);
  };
  if (symmetry == HeadingSymmetry::kAxisymmetric) {
    // 72 rotated copies (5 deg): the integrand is a trigonometric polynomial of order <= 2
    const double b0 = s.headings_deg.front();
    for (int k = 0; k < 72; ++k) add(b0 + 5.0 * k, rotate(s.x.front(), kPi / 180.0 * 5.0 * k));
  } else {
    for (size_t h = 0; h < s.x.size(); ++h) add(s.headings_deg[h], s.x[h]);
    if (symmetry == HeadingSymmetry::kXzPlane) {
      for (size_t h = 0; h < s.x.size(); ++h) {
        CVecX m = s.x[h];
        for (Eigen::Index i = 0; i < m.size(); ++i)
          if (i % 6 == 1 || i % 6 == 3 || i % 6 == 5) m(i) = -m(i);
        add(-s.headings_deg[h], m);
      }
    }
  }
  std::sort(pts.begin(), pts.end(), [](const auto& a, const auto& b) { return a.first < b.first; });
  if (pts.size() < 2 && symmetry != HeadingSymmetry::kAxisymmetric)
    throw std::invalid_argument("Haskind: one heading does not cover the circle (declare the body axisymmetric)");
  double max_step = 0;
  for (size_t i = 1; i < pts.size(); ++i) max_step = std::max(max_step, pts[i].first - pts[i - 1].first);
  const double wrap_gap = pts.front().first + 360.0 - pts.back().first;
  if (wrap_gap > max_step * (1 + 1e-9) + 1e-9)
    throw std::invalid_argument("Haskind: the headings leave a gap of " + std::to_string(wrap_gap) +
                                " deg on the circle (largest step " + std::to_string(max_step) +
                                " deg); give the full circle or declare a symmetry");
  HeadingSamples out;
  for (auto& p : pts) {
    out.headings_deg.push_back(p.first);
    out.x.push_back(p.second);
  }
  return out;
}

MatX heading_integral(const HeadingSamples& c) {
  const size_t n = c.x.size();
  const Eigen::Index nd = c.x.front().size();
  MatX sum = MatX::Zero(nd, nd);
  for (size_t h = 0; h < n; ++h) {
    const double prev = h == 0 ? c.headings_deg.back() - 360.0 : c.headings_deg[h - 1];
    const double next = h + 1 == n ? c.headings_deg.front() + 360.0 : c.headings_deg[h + 1];
    const double w = 0.5 * (next - prev) * kPi / 180.0;  // trapezoid weight on the periodic grid [rad]
    sum += w * (c.x[h] * c.x[h].adjoint()).real();
  }
  return 0.5 * (sum + sum.transpose());
}

double haskind_factor(double omega, double depth, double rho, double g) {
  if (!(omega > 0)) throw std::invalid_argument("Haskind: omega must be > 0");
  const double k = env::wave_number(omega, depth, g);
  const double cg = env::group_velocity(omega, depth, g);
  return k / (8.0 * kPi * rho * g * cg);
}

MatX haskind_damping(double omega, const HeadingSamples& samples, HeadingSymmetry symmetry, double depth, double rho,
                     double g) {
  return haskind_factor(omega, depth, rho, g) * heading_integral(complete_circle(samples, symmetry));
}

std::vector<MatX> haskind_damping(const HydroDatabase& db, HeadingSymmetry symmetry, double depth, double rho,
                                  double g) {
  const HeadingTable& t = db.excitation_table();
  std::vector<MatX> out;
  for (size_t w = 0; w < t.omega.size(); ++w) {
    HeadingSamples s;
    s.headings_deg = t.headings_deg;
    for (size_t h = 0; h < t.headings_deg.size(); ++h) s.x.push_back(t.values[h][w]);
    out.push_back(haskind_damping(t.omega[w], s, symmetry, depth, rho, g));
  }
  return out;
}

}  // namespace coral::hydro
