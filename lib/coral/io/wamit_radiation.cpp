#include "coral/io/wamit_radiation.hpp"

#include <algorithm>
#include <map>
#include <stdexcept>

#include "coral/core/error.hpp"
#include "coral/core/text.hpp"

namespace coral::io {
namespace {

struct RadRow {
  size_t i, j;
  double a, b;
  size_t row;
};
struct RadBlock {
  WamitFrequency f;
  double column = 0.0;
  size_t first_row = 0;
  std::map<std::pair<size_t, size_t>, RadRow> rows;
};

}  // namespace

WamitRadiation read_wamit_1(const std::string& path, const WamitReadOptions& o) {
  detail::WamitTable t(path);
  const size_t limit = o.nbody ? 6 * o.nbody : 0;
  const std::string layout = "PER I J Abar Bbar; PER I J Abar at PER = -1 / 0";
  std::map<double, RadBlock> blocks;
  size_t max_index = 0;
  for (size_t r = 0; r < t.rows(); ++r) {
    t.expect_columns(r, {4, 5}, layout);
    const double per = t.number(r, 0, o.first_column == WamitFirstColumn::kPeriod ? "PER" : "OMEGA");
    WamitFrequency f;
    try {
      f = classify_first_column(per, o.first_column);
    } catch (const std::invalid_argument& e) {
      t.fail(r, "PER", e.what());
    }
    const size_t i = detail::checked_dof(t, r, 1, "I", limit);
    const size_t j = detail::checked_dof(t, r, 2, "J", limit);
    max_index = std::max({max_index, i + 1, j + 1});
    const double a = t.number(r, 3, "Abar");
    double b = 0.0;
    if (f.point == WamitPoint::kRegular) {
      if (t.columns(r) != 5) t.fail(r, "", "expected 5 columns (PER I J Abar Bbar) at a regular frequency, got 4");
      b = t.number(r, 4, "Bbar");
    } else if (t.columns(r) == 5) {
      b = t.number(r, 4, "Bbar");
      if (b != 0.0) t.fail(r, "Bbar", "damping given at the zero/infinite-frequency limit (must be absent or 0)");
    }
    auto [it, fresh] = blocks.try_emplace(per);
    RadBlock& blk = it->second;
    if (fresh) {
      blk.f = f;
      blk.column = per;
      blk.first_row = r;
    }
    auto [rit, new_row] = blk.rows.try_emplace({i, j}, RadRow{i, j, a, b, r});
    if (!new_row) {
      const RadRow& old = rit->second;
      if (!detail::agree(old.a, a, o.duplicate_rel_tol) || !detail::agree(old.b, b, o.duplicate_rel_tol))
        t.fail(r, "",
               "duplicate row for " + detail::describe_first_column(per, o.first_column) + " (I,J) = (" +
                   std::to_string(i + 1) + "," + std::to_string(j + 1) + ") disagrees with line " +
                   std::to_string(t.line(old.row)) + " (" + format_number(old.a) + " " + format_number(old.b) +
                   " vs " + format_number(a) + " " + format_number(b) + ")");
    }
  }
  WamitRadiation d;
  d.file = path;
  d.first_column = o.first_column;
  d.ndof = detail::resolve_ndof(o, max_index);
  const size_t n = d.ndof;
  d.present = MaskX::Constant(n, n, false);
  // union of listed pairs, remembering where each pair was first seen
  std::map<std::pair<size_t, size_t>, size_t> first_seen;
  for (const auto& [key, blk] : blocks)
    for (const auto& [ij, row] : blk.rows) {
      d.present(ij.first, ij.second) = true;
      auto [it, fresh] = first_seen.try_emplace(ij, row.row);
      if (!fresh && row.row < it->second) it->second = row.row;
    }
  // every block must list every pair (WAMIT omits a pair at all frequencies or none)
  std::vector<const RadBlock*> regular;
  for (const auto& [key, blk] : blocks) {
    for (const auto& [ij, r0] : first_seen)
      if (!blk.rows.count(ij))
        t.fail(blk.first_row, "",
               detail::describe_first_column(blk.column, o.first_column) + " has no row for (I,J) = (" +
                   std::to_string(ij.first + 1) + "," + std::to_string(ij.second + 1) +
                   "), which is listed at other frequencies (first at line " + std::to_string(t.line(r0)) + ")");
    if (blk.f.point == WamitPoint::kRegular) regular.push_back(&blk);
  }
  std::sort(regular.begin(), regular.end(), [](const RadBlock* x, const RadBlock* y) { return x->f.omega < y->f.omega; });
  auto fill = [n](const RadBlock& blk, MatX& a, MatX* b) {
    a = MatX::Zero(n, n);
    if (b) *b = MatX::Zero(n, n);
    for (const auto& [ij, row] : blk.rows) {
      a(ij.first, ij.second) = row.a;
      if (b) (*b)(ij.first, ij.second) = row.b;
    }
  };
  for (const RadBlock* blk : regular) {
    d.omega.push_back(blk->f.omega);
    d.column.push_back(blk->column);
    d.a.emplace_back();
    d.b.emplace_back();
    fill(*blk, d.a.back(), &d.b.back());
  }
  for (const auto& [key, blk] : blocks) {
    if (blk.f.point == WamitPoint::kZeroFrequency) fill(blk, d.a_zero.emplace(), nullptr);
    if (blk.f.point == WamitPoint::kInfiniteFrequency) fill(blk, d.a_infinite.emplace(), nullptr);
  }
  return d;
}

void write_wamit_1(const std::string& path, const WamitRadiation& d, const WamitWriteOptions& w) {
  const size_t n = d.ndof;
  if (d.a.size() != d.omega.size() || d.b.size() != d.omega.size() || d.column.size() != d.omega.size())
    throw std::invalid_argument("write_wamit_1: omega/column/a/b sizes differ");
  if (d.present.rows() != static_cast<Eigen::Index>(n) || d.present.cols() != static_cast<Eigen::Index>(n))
    throw std::invalid_argument("write_wamit_1: present mask is not ndof x ndof");
  detail::AtomicFile out(path);
  std::FILE* f = out.get();
  std::fprintf(f, "%s\n", detail::header_line(w, path).c_str());
  auto block = [&](double col, const MatX& a, const MatX* b) {
    for (size_t i = 0; i < n; ++i)
      for (size_t j = 0; j < n; ++j) {
        if (!d.present(i, j)) continue;
        std::fprintf(f, "%s %5zu %5zu%s", detail::fmt(col, w.digits).c_str(), i + 1, j + 1,
                     detail::fmt(a(i, j), w.digits).c_str());
        if (b) std::fprintf(f, "%s", detail::fmt((*b)(i, j), w.digits).c_str());
        std::fprintf(f, "\n");
      }
  };
  if (d.a_zero) block(first_column_value(WamitPoint::kZeroFrequency, d.first_column), *d.a_zero, nullptr);
  if (d.a_infinite) block(first_column_value(WamitPoint::kInfiniteFrequency, d.first_column), *d.a_infinite, nullptr);
  for (size_t k = 0; k < d.omega.size(); ++k) block(d.column[k], d.a[k], &d.b[k]);
  out.commit();
}

WamitHydrostatics read_wamit_hst(const std::string& path, const WamitReadOptions& o) {
  detail::WamitTable t(path);
  const size_t limit = o.nbody ? 6 * o.nbody : 0;
  struct Entry {
    double c;
    size_t row;
  };
  std::map<std::pair<size_t, size_t>, Entry> rows;
  size_t max_index = 0;
  for (size_t r = 0; r < t.rows(); ++r) {
    t.expect_columns(r, {3}, "I J Cbar");
    const size_t i = detail::checked_dof(t, r, 0, "I", limit);
    const size_t j = detail::checked_dof(t, r, 1, "J", limit);
    max_index = std::max({max_index, i + 1, j + 1});
    const double c = t.number(r, 2, "Cbar");
    auto [it, fresh] = rows.try_emplace({i, j}, Entry{c, r});
    if (!fresh && !detail::agree(it->second.c, c, o.duplicate_rel_tol))
      t.fail(r, "", "duplicate row for (I,J) = (" + std::to_string(i + 1) + "," + std::to_string(j + 1) +
                        ") disagrees with line " + std::to_string(t.line(it->second.row)));
  }
  WamitHydrostatics d;
  d.file = path;
  d.ndof = detail::resolve_ndof(o, max_index);
  d.c = MatX::Zero(d.ndof, d.ndof);
  d.present = MaskX::Constant(d.ndof, d.ndof, false);
  for (const auto& [ij, e] : rows) {
    d.c(ij.first, ij.second) = e.c;
    d.present(ij.first, ij.second) = true;
  }
  return d;
}

void write_wamit_hst(const std::string& path, const WamitHydrostatics& d, const WamitWriteOptions& w) {
  detail::AtomicFile out(path);
  std::FILE* f = out.get();
  std::fprintf(f, "%s\n", detail::header_line(w, path).c_str());
  for (size_t i = 0; i < d.ndof; ++i)
    for (size_t j = 0; j < d.ndof; ++j)
      if (d.present(i, j))
        std::fprintf(f, " %5zu %5zu%s\n", i + 1, j + 1, detail::fmt(d.c(i, j), w.digits).c_str());
  out.commit();
}

}  // namespace coral::io
