#include "coral/core/units.hpp"

#include <array>
#include <cctype>
#include <charconv>
#include <cmath>
#include <stdexcept>
#include <string>
#include <vector>

#include "coral/core/text.hpp"
#include "coral/core/types.hpp"

namespace coral {

std::string Dimension::str() const {
  std::string s;
  auto add = [&](const char* n, int e) {
    if (e == 0) return;
    if (!s.empty()) s += ' ';
    s += n;
    if (e != 1) s += "^" + std::to_string(e);
  };
  add("kg", mass);
  add("m", length);
  add("s", time);
  add("rad", angle);
  return s.empty() ? "1" : s;
}

namespace {

struct UnitEntry {
  const char* name;
  double factor;
  Dimension dim;
};

constexpr double kLbm = 0.45359237;              // [kg]
constexpr double kLbf = kLbm * kStandardGravity;  // [N]

const std::array kUnits = {
    UnitEntry{"m", 1.0, dim::length}, UnitEntry{"mm", 1e-3, dim::length},
    UnitEntry{"cm", 1e-2, dim::length}, UnitEntry{"km", 1e3, dim::length},
    UnitEntry{"ft", 0.3048, dim::length}, UnitEntry{"in", 0.0254, dim::length},
    UnitEntry{"nmi", 1852.0, dim::length},
    UnitEntry{"kg", 1.0, dim::mass}, UnitEntry{"g", 1e-3, dim::mass},
    UnitEntry{"t", 1e3, dim::mass}, UnitEntry{"tonne", 1e3, dim::mass},
    UnitEntry{"tonnes", 1e3, dim::mass}, UnitEntry{"MT", 1e3, dim::mass},
    UnitEntry{"lb", kLbm, dim::mass}, UnitEntry{"lbs", kLbm, dim::mass},
    UnitEntry{"N", 1.0, dim::force}, UnitEntry{"kN", 1e3, dim::force},
    UnitEntry{"MN", 1e6, dim::force}, UnitEntry{"GN", 1e9, dim::force},
    UnitEntry{"lbf", kLbf, dim::force}, UnitEntry{"kip", 1e3 * kLbf, dim::force},
    UnitEntry{"kips", 1e3 * kLbf, dim::force}, UnitEntry{"kgf", kStandardGravity, dim::force},
    UnitEntry{"tf", 1e3 * kStandardGravity, dim::force},
    UnitEntry{"s", 1.0, dim::time}, UnitEntry{"sec", 1.0, dim::time},
    UnitEntry{"min", 60.0, dim::time}, UnitEntry{"h", 3600.0, dim::time},
    UnitEntry{"hr", 3600.0, dim::time},
    UnitEntry{"kn", 1852.0 / 3600.0, dim::velocity}, UnitEntry{"kt", 1852.0 / 3600.0, dim::velocity},
    UnitEntry{"knot", 1852.0 / 3600.0, dim::velocity},
    UnitEntry{"knots", 1852.0 / 3600.0, dim::velocity},
    UnitEntry{"rad", 1.0, dim::angle}, UnitEntry{"deg", kDegToRad, dim::angle},
    UnitEntry{"Pa", 1.0, dim::pressure}, UnitEntry{"kPa", 1e3, dim::pressure},
    UnitEntry{"MPa", 1e6, dim::pressure}, UnitEntry{"GPa", 1e9, dim::pressure},
    UnitEntry{"bar", 1e5, dim::pressure}, UnitEntry{"psi", kLbf / (0.0254 * 0.0254), dim::pressure},
    UnitEntry{"ksi", 1e3 * kLbf / (0.0254 * 0.0254), dim::pressure},
};

class UnitParser {
 public:
  explicit UnitParser(std::string_view s) : s_(s) {}

  std::optional<Unit> parse(std::string* err) {
    skip_space();
    if (at_end()) return fail(err, "empty unit");
    auto u = product(err);
    if (!u) return std::nullopt;
    skip_space();
    if (!at_end()) return fail(err, "unexpected '" + std::string(1, s_[pos_]) + "'");
    return u;
  }

 private:
  std::string_view s_;
  size_t pos_ = 0;

  bool at_end() const { return pos_ >= s_.size(); }
  void skip_space() {
    while (!at_end() && s_[pos_] == ' ') ++pos_;
  }
  std::optional<Unit> fail(std::string* err, const std::string& m) {
    if (err) *err = m;
    return std::nullopt;
  }

  std::optional<Unit> product(std::string* err) {
    auto first = factor(err);
    if (!first) return std::nullopt;
    Unit acc = *first;
    for (;;) {
      size_t save = pos_;
      skip_space();
      if (at_end() || s_[pos_] == ')') {
        pos_ = save;
        break;
      }
      bool divide = false;
      char c = s_[pos_];
      if (c == '/' ) {
        divide = true;
        ++pos_;
      } else if (c == '*' || c == '-') {
        ++pos_;
      } else if (s_.substr(pos_, 2) == "\xc2\xb7") {  // middle dot
        pos_ += 2;
      } else if (pos_ == save) {
        return fail(err, "unexpected '" + std::string(1, c) + "'");
      }
      skip_space();
      auto f = factor(err);
      if (!f) return std::nullopt;
      if (divide) {
        acc.factor /= f->factor;
        acc.dimension = acc.dimension * f->dimension.pow(-1);
      } else {
        acc.factor *= f->factor;
        acc.dimension = acc.dimension * f->dimension;
      }
    }
    return acc;
  }

  /// Reads the digits of an exponent (at most 2, so no overflow and no absurd powers).
  bool digits(int& power, std::string* err) {
    power = 0;
    int n = 0;
    while (!at_end() && std::isdigit(static_cast<unsigned char>(s_[pos_]))) {
      power = power * 10 + (s_[pos_++] - '0');
      if (++n > 2) {
        fail(err, "exponent too large (at most 2 digits)");
        return false;
      }
    }
    return true;
  }

  std::optional<Unit> factor(std::string* err) {
    std::optional<Unit> base;
    if (!at_end() && s_[pos_] == '(') {
      ++pos_;
      base = product(err);
      if (!base) return std::nullopt;
      skip_space();
      if (at_end() || s_[pos_] != ')') return fail(err, "missing ')'");
      ++pos_;
    } else {
      size_t start = pos_;
      while (!at_end() && std::isalpha(static_cast<unsigned char>(s_[pos_]))) ++pos_;
      if (start == pos_) {
        if (at_end()) return fail(err, "missing unit after operator");
        return fail(err, "unexpected '" + std::string(1, s_[pos_]) + "'");
      }
      std::string_view name = s_.substr(start, pos_ - start);
      for (const auto& e : kUnits) {
        if (name == e.name) base = Unit{e.factor, e.dim};
      }
      if (!base) {
        std::vector<std::string> names;
        for (const auto& e : kUnits) names.emplace_back(e.name);
        const std::string hint = closest_match(name, names);
        return fail(err, "unknown unit '" + std::string(name) + "'" +
                             (hint.empty() ? std::string() : "; did you mean '" + hint + "'?"));
      }
    }
    // optional power: ^n, ^-n or trailing digits (m2, s-1 not allowed: '-' multiplies)
    int power = 1;
    if (!at_end() && s_[pos_] == '^') {
      ++pos_;
      int sign = 1;
      if (!at_end() && (s_[pos_] == '-' || s_[pos_] == '+')) {
        sign = s_[pos_] == '-' ? -1 : 1;
        ++pos_;
      }
      if (at_end() || !std::isdigit(static_cast<unsigned char>(s_[pos_])))
        return fail(err, "missing exponent after '^'");
      if (!digits(power, err)) return std::nullopt;
      power *= sign;
    } else if (!at_end() && std::isdigit(static_cast<unsigned char>(s_[pos_]))) {
      if (!digits(power, err)) return std::nullopt;
    }
    return Unit{std::pow(base->factor, power), base->dimension.pow(power)};
  }
};

std::string_view trim(std::string_view s) {
  while (!s.empty() && std::isspace(static_cast<unsigned char>(s.front()))) s.remove_prefix(1);
  while (!s.empty() && std::isspace(static_cast<unsigned char>(s.back()))) s.remove_suffix(1);
  return s;
}

}  // namespace

std::optional<Unit> parse_unit(std::string_view text, std::string* error) {
  return UnitParser(trim(text)).parse(error);
}

std::optional<double> parse_number(std::string_view text) {
  text = trim(text);
  if (text.empty()) return std::nullopt;
  if (text.front() == '+') text.remove_prefix(1);
  double v = 0.0;
  auto [ptr, ec] = std::from_chars(text.data(), text.data() + text.size(), v);
  if (ec != std::errc() || ptr != text.data() + text.size() || !std::isfinite(v)) return std::nullopt;
  return v;
}

Quantity parse_quantity(std::string_view text) {
  text = trim(text);
  if (text.empty()) throw std::invalid_argument("empty value");
  // the number ends at the first space or at the first letter that cannot continue it
  size_t split = 0;
  const char* b = text.data();
  double v = 0.0;
  const char* start = b;
  if (*start == '+') ++start;
  auto [ptr, ec] = std::from_chars(start, b + text.size(), v);
  if (ec == std::errc::result_out_of_range)
    throw std::invalid_argument("'" + std::string(text) + "' is out of range of a double");
  if (ec != std::errc() || ptr == start)
    throw std::invalid_argument("'" + std::string(text) + "' is not a number");
  if (!std::isfinite(v)) throw std::invalid_argument("'" + std::string(text) + "' is not finite");
  split = static_cast<size_t>(ptr - b);
  Quantity q;
  std::string_view rest = trim(text.substr(split));
  if (rest.empty()) {
    q.si = v;
    return q;
  }
  std::string err;
  auto u = parse_unit(rest, &err);
  if (!u) throw std::invalid_argument("in '" + std::string(text) + "': " + err);
  q.si = v * u->factor;
  q.dimension = u->dimension;
  q.had_unit = true;
  return q;
}

double parse_quantity_as(std::string_view text, const Dimension& expected, double plain_scale) {
  Quantity q = parse_quantity(text);
  if (!q.had_unit) return q.si * plain_scale;
  if (!(q.dimension == expected)) {
    throw std::invalid_argument("unit of '" + std::string(trim(text)) + "' has dimension " + q.dimension.str() +
                                ", expected " + expected.str());
  }
  return q.si;
}

}  // namespace coral
