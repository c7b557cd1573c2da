#include "coral/io/wamit_common.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>

#include "coral/core/error.hpp"
#include "coral/core/text.hpp"
#include "coral/core/types.hpp"
#include "coral/core/units.hpp"

namespace coral::io {

std::string to_string(WamitFirstColumn c) { return c == WamitFirstColumn::kPeriod ? "period" : "frequency"; }

WamitFirstColumn parse_wamit_first_column(std::string_view text) {
  if (text == "period") return WamitFirstColumn::kPeriod;
  if (text == "frequency") return WamitFirstColumn::kFrequency;
  throw std::invalid_argument("'" + std::string(text) + "' is not a WAMIT first column (period | frequency)");
}

WamitFrequency classify_first_column(double v, WamitFirstColumn c) {
  const bool minus_one = std::abs(v + 1.0) <= 1e-12;
  WamitFrequency f;
  if (v == 0.0) {
    f.point = c == WamitFirstColumn::kPeriod ? WamitPoint::kInfiniteFrequency : WamitPoint::kZeroFrequency;
    f.omega = c == WamitFirstColumn::kPeriod ? HUGE_VAL : 0.0;
    return f;
  }
  if (minus_one) {
    f.point = c == WamitFirstColumn::kPeriod ? WamitPoint::kZeroFrequency : WamitPoint::kInfiniteFrequency;
    f.omega = c == WamitFirstColumn::kPeriod ? 0.0 : HUGE_VAL;
    return f;
  }
  if (v < 0.0)
    throw std::invalid_argument("negative " + to_string(c) + " " + format_number(v) +
                                " (only -1 marks a limit)");
  f.omega = c == WamitFirstColumn::kPeriod ? kTwoPi / v : v;
  return f;
}

double first_column_value(double omega, WamitFirstColumn c) {
  return c == WamitFirstColumn::kPeriod ? kTwoPi / omega : omega;
}

double first_column_value(WamitPoint limit, WamitFirstColumn c) {
  const bool zero = limit == WamitPoint::kZeroFrequency;
  if (c == WamitFirstColumn::kPeriod) return zero ? -1.0 : 0.0;
  return zero ? 0.0 : -1.0;
}

namespace detail {

WamitTable::WamitTable(const std::string& path) : file_(path) {
  std::ifstream in(path);
  if (!in) throw InputError({path, 0, ""}, "cannot open WAMIT file");
  std::string text;
  int line = 0;
  bool data_started = false;
  while (std::getline(in, text)) {
    ++line;
    if (!text.empty() && text.back() == '\r') text.pop_back();
    std::vector<std::string> tok = split_whitespace(text);
    if (tok.empty()) continue;
    if (!data_started) {
      // header: leading lines whose first token is not a number
      if (!parse_number(tok.front())) {
        header_.push_back(text);
        continue;
      }
      data_started = true;
    }
    rows_.push_back({line, std::move(tok)});
  }
  if (rows_.empty()) throw InputError({path, line, ""}, "no numeric data rows in WAMIT file");
}

void WamitTable::fail(size_t r, const std::string& key, const std::string& message) const {
  fail_line(r < rows_.size() ? rows_[r].line : 0, key, message);
}

void WamitTable::fail_line(int line, const std::string& key, const std::string& message) const {
  throw InputError({file_, line, key}, message);
}

void WamitTable::expect_columns(size_t r, std::initializer_list<size_t> allowed, const std::string& layout) const {
  const size_t n = rows_[r].tokens.size();
  if (std::find(allowed.begin(), allowed.end(), n) != allowed.end()) return;
  std::string want;
  for (size_t a : allowed) want += (want.empty() ? "" : " or ") + std::to_string(a);
  fail(r, "", "expected " + want + " columns (" + layout + "), got " + std::to_string(n) +
                  (n < *std::min_element(allowed.begin(), allowed.end()) ? " (truncated line?)" : ""));
}

double WamitTable::number(size_t r, size_t c, const char* name) const {
  const std::string& s = rows_[r].tokens.at(c);
  auto v = parse_number(s);
  if (!v) {
    double raw = 0.0;
    auto [p, ec] = std::from_chars(s.data(), s.data() + s.size(), raw);
    const bool nonfinite = ec == std::errc() && p == s.data() + s.size() && !std::isfinite(raw);
    fail(r, name, "'" + s + "' is not " + (nonfinite ? "a finite number" : "a number"));
  }
  return *v;
}

long WamitTable::integer(size_t r, size_t c, const char* name) const {
  const std::string& s = rows_[r].tokens.at(c);
  long v = 0;
  const char* b = s.data();
  if (!s.empty() && s.front() == '+') ++b;
  auto [p, ec] = std::from_chars(b, s.data() + s.size(), v);
  if (ec != std::errc() || p != s.data() + s.size()) fail(r, name, "'" + s + "' is not an integer");
  return v;
}

size_t checked_dof(const WamitTable& t, size_t r, size_t c, const char* name, size_t limit, bool allow_negative) {
  long v = t.integer(r, c, name);
  long a = allow_negative ? std::labs(v) : v;
  if (a < 1) t.fail(r, name, "DOF index " + std::to_string(v) + " must be >= 1");
  if (limit > 0 && static_cast<size_t>(a) > limit)
    t.fail(r, name,
           "DOF index " + std::to_string(v) + " out of range 1.." + std::to_string(limit) + " (6 x " +
               std::to_string(limit / 6) + " bodies)");
  return static_cast<size_t>(a - 1);
}

size_t resolve_ndof(const WamitReadOptions& o, size_t max_index) {
  if (o.nbody > 0) return 6 * o.nbody;
  return 6 * ((max_index + 5) / 6);
}

bool agree(double a, double b, double rel_tol) {
  return std::abs(a - b) <= rel_tol * std::max(std::abs(a), std::abs(b)) || a == b;
}

std::string fmt(double v, int digits) {
  digits = std::clamp(digits, 2, 17);
  char buf[64];
  std::snprintf(buf, sizeof buf, " %.*E", digits - 1, v);
  return buf;
}

std::string describe_first_column(double v, WamitFirstColumn c) {
  const bool per = c == WamitFirstColumn::kPeriod;
  return (per ? "period " : "frequency ") + format_number(v) + (per ? " s" : " rad/s");
}

std::string header_line(const WamitWriteOptions& w, const std::string& path) {
  if (!w.header.empty()) {
    std::string h = w.header;
    std::replace(h.begin(), h.end(), '\n', ' ');
    auto tok = split_whitespace(h);
    if (!tok.empty() && parse_number(tok.front())) h = "# " + h;  // never looks like data
    return " " + h;
  }
  return " CORAL WAMIT-format output -- " + std::filesystem::path(path).filename().string();
}

AtomicFile::AtomicFile(const std::string& path) : path_(path), tmp_(path + ".tmp") {
  f_ = std::fopen(tmp_.c_str(), "w");
  if (!f_) throw Error("cannot write '" + tmp_ + "'");
}

AtomicFile::~AtomicFile() {
  if (f_) {
    std::fclose(f_);
    std::remove(tmp_.c_str());
  }
}

void AtomicFile::commit() {
  const bool bad = std::ferror(f_) != 0;
  const bool closed_ok = std::fclose(f_) == 0;
  f_ = nullptr;
  if (bad || !closed_ok) {
    std::remove(tmp_.c_str());
    throw Error("error writing '" + tmp_ + "'");
  }
  std::error_code ec;
  std::filesystem::rename(tmp_, path_, ec);
  if (ec) throw Error("cannot rename '" + tmp_ + "' to '" + path_ + "': " + ec.message());
}

}  // namespace detail
}  // namespace coral::io
