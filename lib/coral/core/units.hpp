#pragma once
/// Unit-bearing values of case files: "12.5 ft", "1180 kips", "2 kn", "45 deg",
/// "385.3 kgf/m", "5.91e4 kN m^2". Plain numbers are SI. The unit expression is a
/// product of unit names with optional integer powers (`m^2`, `s^-1`, `m2`),
/// separated by spaces, `*`, `-` or `·`; `/` divides by the next factor only
/// and parentheses group (`N/(m/s)^2`).
#include <optional>
#include <string>
#include <string_view>

namespace coral {

/// Physical dimension as exponents of mass, length, time and plane angle.
struct Dimension {
  int mass = 0, length = 0, time = 0, angle = 0;
  bool operator==(const Dimension&) const = default;
  Dimension operator*(const Dimension& o) const {
    return {mass + o.mass, length + o.length, time + o.time, angle + o.angle};
  }
  Dimension pow(int p) const { return {mass * p, length * p, time * p, angle * p}; }
  /// Readable SI form, e.g. "kg m^-1 s^-2"; "1" for dimensionless.
  std::string str() const;
};

namespace dim {
inline constexpr Dimension none{};
inline constexpr Dimension length{0, 1, 0, 0};
inline constexpr Dimension area{0, 2, 0, 0};
inline constexpr Dimension volume{0, 3, 0, 0};
inline constexpr Dimension mass{1, 0, 0, 0};
inline constexpr Dimension time{0, 0, 1, 0};
inline constexpr Dimension angle{0, 0, 0, 1};
inline constexpr Dimension velocity{0, 1, -1, 0};
inline constexpr Dimension acceleration{0, 1, -2, 0};
inline constexpr Dimension angular_frequency{0, 0, -1, 1};
inline constexpr Dimension force{1, 1, -2, 0};
inline constexpr Dimension moment{1, 2, -2, 0};
inline constexpr Dimension force_per_length{1, 0, -2, 0};  ///< also N/m stiffness
inline constexpr Dimension mass_per_length{1, -1, 0, 0};
inline constexpr Dimension density{1, -3, 0, 0};
inline constexpr Dimension pressure{1, -1, -2, 0};
inline constexpr Dimension inertia{1, 2, 0, 0};  ///< kg m^2
inline constexpr Dimension bending_stiffness{1, 3, -2, 0};  ///< N m^2
}  // namespace dim

/// A parsed unit: SI = value * factor.
struct Unit {
  double factor = 1.0;
  Dimension dimension{};
};

/// Parses a unit expression ("kN/m", "ft", "kgf/m", "N m^2"). Returns nullopt
/// and fills `error` when the expression is malformed or names an unknown unit.
std::optional<Unit> parse_unit(std::string_view text, std::string* error = nullptr);

/// Result of reading a quantity.
struct Quantity {
  double si = 0.0;           ///< value in SI units
  Dimension dimension{};     ///< dimension of the unit given (none for a plain number)
  bool had_unit = false;     ///< true when the text carried a unit
};

/// Parses "value [unit]". Throws std::invalid_argument with a readable
/// reason on malformed text (caller adds file/line/key).
Quantity parse_quantity(std::string_view text);

/// Parses text as a quantity of the expected dimension and returns it in SI.
/// A plain number is taken as SI (or, with `plain_scale`, multiplied by it:
/// degrees for `_deg` keys). Throws std::invalid_argument naming the problem.
double parse_quantity_as(std::string_view text, const Dimension& expected, double plain_scale = 1.0);

/// Strict number parse (whole string, finite); nullopt otherwise.
std::optional<double> parse_number(std::string_view text);

}  // namespace coral
