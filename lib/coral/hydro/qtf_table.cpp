#include "coral/hydro/qtf_table.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "coral/core/error.hpp"
#include "coral/core/text.hpp"

namespace coral::hydro {

std::string to_string(NewmanForm f) { return f == NewmanForm::kArithmetic ? "arithmetic" : "geometric"; }

NewmanForm parse_newman_form(std::string_view t) {
  if (t == "arithmetic") return NewmanForm::kArithmetic;
  if (t == "geometric") return NewmanForm::kGeometric;
  throw std::invalid_argument("unknown Newman form '" + std::string(t) + "' (arithmetic | geometric)");
}

QtfTable qtf_table(const Qtf& qtf, const std::string& source) {
  QtfTable t;
  t.kind = qtf.kind;
  t.source = source.empty() ? std::string("full QTF (.") + (qtf.kind == QtfKind::kDifference ? "12d" : "12s") + ")"
                            : source;
  t.omega = qtf.omega;
  t.present = qtf.present;
  std::vector<std::pair<double, size_t>> uni;
  for (size_t p = 0; p < qtf.headings_deg.size(); ++p) {
    if (std::abs(qtf.headings_deg[p][0] - qtf.headings_deg[p][1]) <= 1e-9) uni.emplace_back(qtf.headings_deg[p][0], p);
    else t.bidirectional_ignored = true;
  }
  if (uni.empty()) throw ConfigError("the QTF holds no unidirectional heading pair (beta1 = beta2)");
  std::sort(uni.begin(), uni.end());
  for (const auto& [h, p] : uni) {
    t.headings_deg.push_back(h);
    t.q.push_back(qtf.q[p]);
  }
  if (t.omega.size() < 2) throw ConfigError("the QTF needs at least two frequencies");
  return t;
}

QtfTable newman_table(const std::vector<double>& omega, const std::vector<double>& headings_deg,
                      const std::vector<std::vector<VecX>>& diag, const io::MaskVecX& present, NewmanForm form,
                      const std::string& source) {
  QtfTable t;
  t.kind = QtfKind::kDifference;
  t.newman = true;
  t.source = source;
  t.omega = omega;
  t.headings_deg = headings_deg;
  t.present = present;
  if (omega.size() < 2) throw ConfigError("the Newman approximation needs drift coefficients at two frequencies or more");
  const size_t n = omega.size(), ndof = static_cast<size_t>(present.size());
  const auto ni = static_cast<Eigen::Index>(n);
  for (size_t h = 0; h < headings_deg.size(); ++h) {
    std::vector<CMatX> mats(ndof, CMatX::Zero(ni, ni));
    for (size_t d = 0; d < ndof; ++d) {
      if (!present(static_cast<Eigen::Index>(d))) continue;
      for (size_t i = 0; i < n; ++i)
        for (size_t j = 0; j < n; ++j) {
          const double a = diag[h][i](static_cast<Eigen::Index>(d)), b = diag[h][j](static_cast<Eigen::Index>(d));
          double v = 0.5 * (a + b);
          if (form == NewmanForm::kGeometric) v = (a + b >= 0 ? 1.0 : -1.0) * std::sqrt(std::abs(a * b));
          mats[d](static_cast<Eigen::Index>(i), static_cast<Eigen::Index>(j)) = v;
        }
    }
    t.q.push_back(std::move(mats));
  }
  return t;
}

QtfTable newman_table(const MeanDrift& drift, NewmanForm form) {
  std::vector<std::pair<double, size_t>> uni;
  bool bidir = false;
  for (size_t p = 0; p < drift.headings_deg.size(); ++p) {
    if (std::abs(drift.headings_deg[p][0] - drift.headings_deg[p][1]) <= 1e-9) uni.emplace_back(drift.headings_deg[p][0], p);
    else bidir = true;
  }
  if (uni.empty()) throw ConfigError("the mean-drift data hold no unidirectional heading");
  std::sort(uni.begin(), uni.end());
  std::vector<double> heads;
  std::vector<std::vector<VecX>> diag;
  for (const auto& [h, p] : uni) {
    heads.push_back(h);
    std::vector<VecX> col;
    for (const CVecX& f : drift.force[p]) col.push_back(f.real());
    diag.push_back(std::move(col));
  }
  QtfTable t = newman_table(drift.omega, heads, diag, drift.present, form,
                            "Newman " + to_string(form) + " from ." + wamit_extension(drift.method) + " (" +
                                to_string(drift.method) + ")");
  t.bidirectional_ignored = bidir;
  return t;
}

QtfTable newman_table_from_diagonal(const Qtf& qtf, NewmanForm form) {
  const QtfTable full = qtf_table(qtf);
  std::vector<std::vector<VecX>> diag;
  const size_t n = full.omega.size(), ndof = full.ndof();
  for (size_t h = 0; h < full.headings_deg.size(); ++h) {
    std::vector<VecX> col(n, VecX::Zero(static_cast<Eigen::Index>(ndof)));
    for (size_t i = 0; i < n; ++i)
      for (size_t d = 0; d < ndof; ++d)
        col[i](static_cast<Eigen::Index>(d)) = full.q[h][d](static_cast<Eigen::Index>(i), static_cast<Eigen::Index>(i)).real();
    diag.push_back(std::move(col));
  }
  QtfTable t = newman_table(full.omega, full.headings_deg, diag, full.present, form,
                            "Newman " + to_string(form) + " from the diagonal of the .12d");
  t.bidirectional_ignored = full.bidirectional_ignored;
  return t;
}

bool preferred_drift_method(const HydroDatabase& db, DriftMethod& m) {
  for (DriftMethod c : {DriftMethod::kControlSurface, DriftMethod::kPressure, DriftMethod::kMomentum})
    if (db.has_mean_drift(c)) {
      m = c;
      return true;
    }
  return false;
}

OmegaBracket bracket_omega(const std::vector<double>& g, double w) {
  OmegaBracket b;
  const size_t n = g.size();
  if (w <= g.front()) {
    b.outside = w < g.front() * (1 - 1e-9);
    return b;
  }
  if (w >= g.back()) {
    b.i0 = b.i1 = n - 1;
    b.outside = w > g.back() * (1 + 1e-9);
    return b;
  }
  const auto it = std::upper_bound(g.begin(), g.end(), w);
  b.i1 = static_cast<size_t>(it - g.begin());
  b.i0 = b.i1 - 1;
  b.w = (w - g[b.i0]) / (g[b.i1] - g[b.i0]);
  return b;
}

double mean_heading_deg(double b1, double b2) {
  double d = std::remainder(b2 - b1, 360.0);  // in [-180, 180]
  return b1 + 0.5 * d;
}

Complex qtf_value(const QtfTable& t, size_t dof, double w1, double w2, double b1, double b2) {
  const OmegaBracket a = bracket_omega(t.omega, w1), b = bracket_omega(t.omega, w2);
  if (t.headings_deg.size() == 1 && std::abs(std::remainder(b1 - t.headings_deg[0], 360.0)) <= 1e-9 &&
      std::abs(std::remainder(b2 - t.headings_deg[0], 360.0)) <= 1e-9)
    return interp2(t.q[0][dof], a, b);
  const HeadingBracket h = bracket_heading(t.headings_deg, mean_heading_deg(b1, b2));
  const Complex v0 = interp2(t.q[h.i0][dof], a, b);
  if (h.i0 == h.i1) return v0;
  return (1.0 - h.w) * v0 + h.w * interp2(t.q[h.i1][dof], a, b);
}

std::vector<CMatX> qtf_at_heading(const QtfTable& t, double heading) {
  const HeadingBracket h = bracket_heading(t.headings_deg, heading);
  std::vector<CMatX> out;
  for (size_t d = 0; d < t.ndof(); ++d) {
    if (h.i0 == h.i1) out.push_back(t.q[h.i0][d]);
    else out.push_back((1.0 - h.w) * t.q[h.i0][d] + h.w * t.q[h.i1][d]);
  }
  return out;
}

}  // namespace coral::hydro
