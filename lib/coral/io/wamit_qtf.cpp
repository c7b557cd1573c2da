#include "coral/io/wamit_qtf.hpp"

#include <algorithm>
#include <map>
#include <stdexcept>
#include <tuple>

#include "coral/core/error.hpp"
#include "coral/core/text.hpp"

namespace coral::io {

std::string to_string(QtfKind k) { return k == QtfKind::kDifference ? "difference" : "sum"; }

namespace {
struct Cell {
  Complex v;
  double mod, pha;
  size_t row;
};
}  // namespace

WamitQtf read_wamit_qtf(const std::string& path, QtfKind kind, const WamitReadOptions& o) {
  detail::WamitTable t(path);
  const size_t limit = o.nbody ? 6 * o.nbody : 0;
  const bool per_mode = o.first_column == WamitFirstColumn::kPeriod;
  const char* n1 = per_mode ? "PER1" : "OMEGA1";
  const char* n2 = per_mode ? "PER2" : "OMEGA2";
  // key: (col1, col2, beta1, beta2, dof)
  using Key = std::tuple<double, double, double, double, size_t>;
  std::map<Key, Cell> cells;
  std::map<double, std::pair<double, size_t>> freqs;  // column -> (omega, first row)
  std::map<std::array<double, 2>, size_t> heads;
  std::map<size_t, size_t> dofs;
  size_t max_index = 0;
  for (size_t r = 0; r < t.rows(); ++r) {
    t.expect_columns(r, {9}, "PER1 PER2 BETA1 BETA2 I Mod Pha Re Im");
    double c[2] = {t.number(r, 0, n1), t.number(r, 1, n2)};
    for (int k = 0; k < 2; ++k) {
      WamitFrequency f;
      try {
        f = classify_first_column(c[k], o.first_column);
      } catch (const std::invalid_argument& e) {
        t.fail(r, k ? n2 : n1, e.what());
      }
      if (f.point != WamitPoint::kRegular) t.fail(r, k ? n2 : n1, "zero/infinite-frequency limit in a QTF file");
      freqs.try_emplace(c[k], std::make_pair(f.omega, r));
    }
    const double b1 = t.number(r, 2, "BETA1"), b2 = t.number(r, 3, "BETA2");
    const size_t i = detail::checked_dof(t, r, 4, "I", limit);
    max_index = std::max(max_index, i + 1);
    const double mod = t.number(r, 5, "Mod"), pha = t.number(r, 6, "Pha");
    const Complex v(t.number(r, 7, "Re"), t.number(r, 8, "Im"));
    heads.try_emplace({b1, b2}, r);
    dofs.try_emplace(i, r);
    auto [it, fresh] = cells.try_emplace(Key{c[0], c[1], b1, b2, i}, Cell{v, mod, pha, r});
    if (!fresh) {
      const Cell& old = it->second;
      const double tol = o.duplicate_rel_tol;
      if (!detail::agree(old.v.real(), v.real(), tol) || !detail::agree(old.v.imag(), v.imag(), tol) ||
          !detail::agree(old.mod, mod, tol) || !detail::agree(old.pha, pha, tol))
        t.fail(r, "", "duplicate row (" + std::string(n1) + " " + format_number(c[0]) + ", " + n2 + " " +
                          format_number(c[1]) + ", I = " + std::to_string(i + 1) + ") disagrees with line " +
                          std::to_string(t.line(old.row)));
    }
  }
  WamitQtf d;
  d.file = path;
  d.kind = kind;
  d.first_column = o.first_column;
  d.ndof = detail::resolve_ndof(o, max_index);
  std::vector<std::pair<double, double>> fl;
  for (const auto& [col, wr] : freqs) fl.emplace_back(wr.first, col);
  std::sort(fl.begin(), fl.end());
  std::map<double, size_t> col_index;
  for (const auto& [w, col] : fl) {
    col_index[col] = d.omega.size();
    d.omega.push_back(w);
    d.column.push_back(col);
  }
  std::map<std::array<double, 2>, size_t> head_index;
  for (const auto& [h, r0] : heads) {
    head_index[h] = d.headings_deg.size();
    d.headings_deg.push_back(h);
  }
  const size_t nw = d.omega.size(), nh = d.headings_deg.size();
  d.present = MaskVecX::Constant(d.ndof, false);
  for (const auto& [i, r0] : dofs) d.present(i) = true;
  d.q.assign(nh, std::vector<CMatX>(d.ndof, CMatX::Zero(nw, nw)));
  d.given.assign(nh, MaskX::Constant(nw, nw, false));
  // per (pair, dof): which cells are given; the `given` mask must be the same for all DOFs
  std::vector<std::vector<MaskX>> known(nh, std::vector<MaskX>(d.ndof, MaskX::Constant(nw, nw, false)));
  std::vector<std::vector<size_t>> first_row(nh, std::vector<size_t>(d.ndof, t.rows()));
  for (const auto& [key, cell] : cells) {
    const auto& [c1, c2, b1, b2, i] = key;
    const size_t h = head_index.at({b1, b2}), a = col_index.at(c1), b = col_index.at(c2);
    d.q[h][i](a, b) = cell.v;
    known[h][i](a, b) = true;
    d.given[h](a, b) = true;
    first_row[h][i] = std::min(first_row[h][i], cell.row);
  }
  // symmetric fill of the other triangle (swapped heading pair)
  for (size_t h = 0; h < nh; ++h) {
    auto sw = head_index.find({d.headings_deg[h][1], d.headings_deg[h][0]});
    if (sw == head_index.end()) continue;
    const size_t hs = sw->second;
    for (size_t i = 0; i < d.ndof; ++i) {
      if (!d.present(i)) continue;
      for (size_t a = 0; a < nw; ++a)
        for (size_t b = 0; b < nw; ++b) {
          if (!d.given[h](a, b) || known[hs][i](b, a)) continue;
          // only fill from a given entry of the same DOF
          if (!cells.count(Key{d.column[a], d.column[b], d.headings_deg[h][0], d.headings_deg[h][1], i})) continue;
          const Complex v = d.q[h][i](a, b);
          d.q[hs][i](b, a) = kind == QtfKind::kDifference ? std::conj(v) : v;
          known[hs][i](b, a) = true;
        }
    }
  }
  for (size_t h = 0; h < nh; ++h)
    for (size_t i = 0; i < d.ndof; ++i) {
      if (!d.present(i)) continue;
      for (size_t a = 0; a < nw; ++a)
        for (size_t b = 0; b < nw; ++b)
          if (!known[h][i](a, b)) {
            const size_t r = first_row[h][i] < t.rows() ? first_row[h][i] : dofs.at(i);
            t.fail(r, "",
                   "QTF entry missing for heading " + format_number(d.headings_deg[h][0]) + "/" +
                       format_number(d.headings_deg[h][1]) + " deg, I = " + std::to_string(i + 1) + ", " + n1 + " " +
                       format_number(d.column[a]) + ", " + n2 + " " + format_number(d.column[b]) +
                       " (neither it nor its symmetric counterpart is in the file)");
          }
    }
  return d;
}

void write_wamit_qtf(const std::string& path, const WamitQtf& d, const WamitWriteOptions& w) {
  const size_t nw = d.omega.size(), nh = d.headings_deg.size();
  if (d.column.size() != nw || d.q.size() != nh || d.given.size() != nh)
    throw std::invalid_argument(path + ": inconsistent QTF sizes");
  detail::AtomicFile out(path);
  std::FILE* f = out.get();
  std::fprintf(f, "%s\n", detail::header_line(w, path).c_str());
  for (size_t h = 0; h < nh; ++h)
    for (size_t b = 0; b < nw; ++b)
      for (size_t a = 0; a < nw; ++a) {
        if (!d.given[h](a, b)) continue;
        for (size_t i = 0; i < d.ndof; ++i) {
          if (!d.present(i)) continue;
          const Complex v = d.q[h][i](a, b);
          std::fprintf(f, "%s%s%s%s %5zu%s%s%s%s\n", detail::fmt(d.column[a], w.digits).c_str(),
                       detail::fmt(d.column[b], w.digits).c_str(), detail::fmt(d.headings_deg[h][0], w.digits).c_str(),
                       detail::fmt(d.headings_deg[h][1], w.digits).c_str(), i + 1,
                       detail::fmt(std::abs(v), w.digits).c_str(), detail::fmt(std::arg(v) * kRadToDeg, w.digits).c_str(),
                       detail::fmt(v.real(), w.digits).c_str(), detail::fmt(v.imag(), w.digits).c_str());
        }
      }
  out.commit();
}

}  // namespace coral::io
