#include "coral/io/wamit_excitation.hpp"

#include <algorithm>
#include <map>
#include <stdexcept>

#include "coral/core/error.hpp"
#include "coral/core/log.hpp"
#include "coral/core/text.hpp"

namespace coral::io {
namespace {

/// Generic table: key (first column, BETA1[, BETA2]), DOF index (signed), complex value.
struct Table {
  size_t ndof = 0;
  std::vector<double> omega, column;
  std::vector<std::array<double, 2>> headings;
  std::vector<std::vector<CVecX>> pos, neg;
  MaskVecX present, present_neg;
};

struct Cell {
  Complex v;
  double mod, pha;
  size_t row;
};
struct Block {
  size_t first_row = 0;
  std::map<long, Cell> dofs;  // signed 1-based index
};

std::string dof_text(long i) { return std::to_string(i); }

Table read_table(const std::string& path, const WamitReadOptions& o, int nbeta, bool allow_negative) {
  detail::WamitTable t(path);
  const size_t limit = o.nbody ? 6 * o.nbody : 0;
  const size_t ncol = static_cast<size_t>(6 + nbeta);
  const std::string layout = nbeta == 1 ? "PER BETA I Mod Pha Re Im" : "PER BETA1 BETA2 I Mod Pha Re Im";
  const char* per_name = o.first_column == WamitFirstColumn::kPeriod ? "PER" : "OMEGA";
  using Key = std::array<double, 3>;  // column, beta1, beta2
  std::map<Key, Block> blocks;
  std::map<double, WamitFrequency> freqs;
  std::map<std::array<double, 2>, size_t> heads;  // heading -> first row
  std::map<double, size_t> freq_first;
  size_t max_index = 0, skipped = 0;
  for (size_t r = 0; r < t.rows(); ++r) {
    t.expect_columns(r, {ncol}, layout);
    const double per = t.number(r, 0, per_name);
    WamitFrequency f;
    try {
      f = classify_first_column(per, o.first_column);
    } catch (const std::invalid_argument& e) {
      t.fail(r, per_name, e.what());
    }
    const double b1 = t.number(r, 1, nbeta == 1 ? "BETA" : "BETA1");
    const double b2 = nbeta == 1 ? b1 : t.number(r, 2, "BETA2");
    const size_t c = static_cast<size_t>(1 + nbeta);
    const size_t idx = detail::checked_dof(t, r, c, "I", limit, allow_negative);
    const long signed_i = t.integer(r, c, "I");
    const double mod = t.number(r, c + 1, "Mod"), pha = t.number(r, c + 2, "Pha");
    const Complex v(t.number(r, c + 3, "Re"), t.number(r, c + 4, "Im"));
    if (f.point != WamitPoint::kRegular) {
      ++skipped;
      continue;
    }
    max_index = std::max(max_index, idx + 1);
    freqs.emplace(per, f);
    freq_first.try_emplace(per, r);
    heads.try_emplace({b1, b2}, r);
    auto [it, fresh] = blocks.try_emplace(Key{per, b1, b2});
    if (fresh) it->second.first_row = r;
    auto [cit, new_cell] = it->second.dofs.try_emplace(signed_i, Cell{v, mod, pha, r});
    if (!new_cell) {
      const Cell& old = cit->second;
      const double tol = o.duplicate_rel_tol;
      if (!detail::agree(old.v.real(), v.real(), tol) || !detail::agree(old.v.imag(), v.imag(), tol) ||
          !detail::agree(old.mod, mod, tol) || !detail::agree(old.pha, pha, tol))
        t.fail(r, "", "duplicate row for " + detail::describe_first_column(per, o.first_column) + ", heading " +
                          format_number(b1) + (nbeta == 2 ? "/" + format_number(b2) : "") + ", I = " +
                          dof_text(signed_i) + " disagrees with line " + std::to_string(t.line(old.row)));
    }
  }
  if (skipped)
    log::warning(path + ": skipped " + std::to_string(skipped) + " rows at the zero/infinite-frequency limits");
  if (blocks.empty()) t.fail_line(t.line(t.rows() - 1), "", "no rows at regular frequencies");
  // DOFs listed anywhere, with first row
  std::map<long, size_t> dof_first;
  for (const auto& [k, blk] : blocks)
    for (const auto& [i, cell] : blk.dofs) {
      auto [it, fresh] = dof_first.try_emplace(i, cell.row);
      if (!fresh) it->second = std::min(it->second, cell.row);
    }
  // completeness: every (frequency, heading) exists and lists every DOF
  for (const auto& [per, f] : freqs)
    for (const auto& [h, hrow] : heads) {
      auto it = blocks.find(Key{per, h[0], h[1]});
      const std::string where = detail::describe_first_column(per, o.first_column) + ", heading " +
                                format_number(h[0]) + (nbeta == 2 ? "/" + format_number(h[1]) : "") + " deg";
      if (it == blocks.end())
        t.fail(freq_first.at(per), "",
               where + ": no rows (that heading is listed elsewhere, first at line " + std::to_string(t.line(hrow)) +
                   ")");
      for (const auto& [i, r0] : dof_first)
        if (!it->second.dofs.count(i))
          t.fail(it->second.first_row, "",
                 where + ": no row for I = " + dof_text(i) + ", which is listed elsewhere (first at line " +
                     std::to_string(t.line(r0)) + ")");
    }
  Table out;
  out.ndof = detail::resolve_ndof(o, max_index);
  out.present = MaskVecX::Constant(out.ndof, false);
  out.present_neg = MaskVecX::Constant(out.ndof, false);
  for (const auto& [i, r0] : dof_first) (i > 0 ? out.present : out.present_neg)(std::labs(i) - 1) = true;
  std::vector<std::pair<double, double>> fl;  // omega, column
  for (const auto& [per, f] : freqs) fl.emplace_back(f.omega, per);
  std::sort(fl.begin(), fl.end());
  for (const auto& [w, c] : fl) {
    out.omega.push_back(w);
    out.column.push_back(c);
  }
  for (const auto& [h, r0] : heads) out.headings.push_back(h);
  const size_t nh = out.headings.size(), nw = out.omega.size();
  out.pos.assign(nh, std::vector<CVecX>(nw, CVecX::Zero(out.ndof)));
  out.neg = out.pos;
  for (size_t ih = 0; ih < nh; ++ih)
    for (size_t iw = 0; iw < nw; ++iw) {
      const Block& blk = blocks.at(Key{out.column[iw], out.headings[ih][0], out.headings[ih][1]});
      for (const auto& [i, cell] : blk.dofs) (i > 0 ? out.pos : out.neg)[ih][iw](std::labs(i) - 1) = cell.v;
    }
  return out;
}

void write_table(const std::string& path, const WamitWriteOptions& w, int nbeta, size_t ndof,
                 const std::vector<double>& column, const std::vector<std::array<double, 2>>& headings,
                 const std::vector<std::vector<CVecX>>& pos, const MaskVecX& present,
                 const std::vector<std::vector<CVecX>>* neg, const MaskVecX* present_neg) {
  const size_t nh = headings.size(), nw = column.size();
  auto check = [&](const std::vector<std::vector<CVecX>>& v, const MaskVecX& m) {
    if (v.size() != nh || static_cast<size_t>(m.size()) != ndof) throw std::invalid_argument(path + ": bad sizes");
    for (const auto& hv : v) {
      if (hv.size() != nw) throw std::invalid_argument(path + ": bad sizes");
      for (const auto& x : hv)
        if (static_cast<size_t>(x.size()) != ndof) throw std::invalid_argument(path + ": bad sizes");
    }
  };
  check(pos, present);
  if (neg) check(*neg, *present_neg);
  detail::AtomicFile out(path);
  std::FILE* f = out.get();
  std::fprintf(f, "%s\n", detail::header_line(w, path).c_str());
  auto row = [&](double col, const std::array<double, 2>& h, long i, Complex v) {
    std::fprintf(f, "%s%s", detail::fmt(col, w.digits).c_str(), detail::fmt(h[0], w.digits).c_str());
    if (nbeta == 2) std::fprintf(f, "%s", detail::fmt(h[1], w.digits).c_str());
    std::fprintf(f, " %5ld%s%s%s%s\n", i, detail::fmt(std::abs(v), w.digits).c_str(),
                 detail::fmt(std::arg(v) * kRadToDeg, w.digits).c_str(), detail::fmt(v.real(), w.digits).c_str(),
                 detail::fmt(v.imag(), w.digits).c_str());
  };
  for (size_t iw = 0; iw < nw; ++iw)
    for (size_t ih = 0; ih < nh; ++ih) {
      for (size_t i = 0; i < ndof; ++i)
        if (present(i)) row(column[iw], headings[ih], static_cast<long>(i + 1), pos[ih][iw](i));
      if (neg)
        for (size_t i = 0; i < ndof; ++i)
          if ((*present_neg)(i)) row(column[iw], headings[ih], -static_cast<long>(i + 1), (*neg)[ih][iw](i));
    }
  out.commit();
}

}  // namespace

WamitExcitation read_wamit_excitation(const std::string& path, const WamitReadOptions& o) {
  Table t = read_table(path, o, 1, false);
  WamitExcitation d;
  d.file = path;
  d.first_column = o.first_column;
  d.ndof = t.ndof;
  d.omega = std::move(t.omega);
  d.column = std::move(t.column);
  for (const auto& h : t.headings) d.headings_deg.push_back(h[0]);
  d.x = std::move(t.pos);
  d.present = t.present;
  return d;
}

void write_wamit_excitation(const std::string& path, const WamitExcitation& d, const WamitWriteOptions& w) {
  std::vector<std::array<double, 2>> h;
  for (double b : d.headings_deg) h.push_back({b, b});
  if (d.omega.size() != d.column.size()) throw std::invalid_argument(path + ": omega/column sizes differ");
  write_table(path, w, 1, d.ndof, d.column, h, d.x, d.present, nullptr, nullptr);
}

WamitMeanDrift read_wamit_drift(const std::string& path, const WamitReadOptions& o) {
  Table t = read_table(path, o, 2, true);
  WamitMeanDrift d;
  d.file = path;
  d.first_column = o.first_column;
  d.ndof = t.ndof;
  d.omega = std::move(t.omega);
  d.column = std::move(t.column);
  d.headings_deg = std::move(t.headings);
  d.f = std::move(t.pos);
  d.alt = std::move(t.neg);
  d.present = t.present;
  d.present_alt = t.present_neg;
  return d;
}

void write_wamit_drift(const std::string& path, const WamitMeanDrift& d, const WamitWriteOptions& w) {
  if (d.omega.size() != d.column.size()) throw std::invalid_argument(path + ": omega/column sizes differ");
  const bool has_alt = d.present_alt.size() == static_cast<Eigen::Index>(d.ndof) && d.present_alt.any();
  write_table(path, w, 2, d.ndof, d.column, d.headings_deg, d.f, d.present, has_alt ? &d.alt : nullptr,
              has_alt ? &d.present_alt : nullptr);
}

}  // namespace coral::io
