#pragma once
/// Comparison studies: a study file (YAML) names a base case, its variants (single
/// variants and cartesian matrices of `--set` overrides, case files, tools and tool
/// arguments) and what to compare (quantities read from each variant's outputs, tables
/// with percentage differences against a reference variant, overlay and bar figures).
/// `parse_study` reads and validates the file (unknown keys are InputErrors naming
/// file:line:key); the expanded variants carry everything needed to run them.
/// Key reference: doc/drafts/coral-report.md, "Input reference".
#include <filesystem>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "coral/core/error.hpp"

namespace coral::report {

/// (column or field, value) pairs a row/element must match (all of them).
using Selector = std::vector<std::pair<std::string, std::string>>;

/// How the rows matched by a selector are reduced to one number.
enum class Reduce { kSingle, kFirst, kLast, kMin, kMax, kAbsMax, kMean, kCount };
std::string to_string(Reduce r);

/// One variant after expansion: what to run and the axis values it stands for.
struct Variant {
  std::string name;                        ///< unique, [A-Za-z0-9._-]
  std::filesystem::path case_file;         ///< absolute
  std::vector<std::string> overrides;      ///< "key.path=value", applied in order
  std::string tool;                        ///< e.g. "coral-rao"
  std::vector<std::string> arguments;      ///< extra tool arguments (after the case file)
  std::vector<std::pair<std::string, std::string>> axes;  ///< axis/tag -> value
  SourceLocation where;                    ///< the study entry it came from
};

/// A number taken from each variant's outputs.
struct QuantitySpec {
  std::string name;       ///< identifier used by tables and figures
  std::string label;      ///< human text (default: name)
  std::string unit;       ///< printed in table headers (may be empty: dimensionless)
  std::string file;       ///< relative to the variant's output folder (.json or CSV)
  std::string json_path;  ///< JSON: path to a number, or to an array of objects
  std::string column;     ///< CSV column / JSON object field
  Selector select;        ///< row (element) filter
  Reduce reduce = Reduce::kSingle;
  double scale = 1.0;     ///< value = scale * raw (unit conversion)
  int precision = 4;      ///< significant digits printed (and kept in summary.json)
  std::vector<std::string> variants;  ///< glob patterns; empty = all variants
  SourceLocation where;
};

/// A table of quantities per variant (one row per variant).
struct TableSpec {
  std::string name;
  std::string title;
  std::vector<std::string> quantities;
  std::vector<std::string> variants;  ///< glob patterns; empty = all
  /// Reference variant for percentage differences; may contain {axis} placeholders,
  /// filled from each row's variant (e.g. "storm-linear-{sea_state}"). Empty: none.
  std::string reference;
  int difference_decimals = 1;  ///< decimals of the "% vs reference" columns
  SourceLocation where;
};

/// A figure: curves of each variant's CSV (overlay) or quantities per variant (bar).
struct FigureSpec {
  enum class Kind { kOverlay, kBar };
  Kind kind = Kind::kOverlay;
  std::string name;  ///< file stem in figures/
  std::string title;
  std::string xlabel, ylabel;  ///< with units "[..]"
  std::vector<std::string> variants;  ///< glob patterns; empty = all
  // overlay
  std::string file, x_column, y_column;
  Selector select;
  double x_scale = 1.0, y_scale = 1.0;
  bool log_x = false, log_y = false;
  std::optional<std::pair<double, double>> x_range, y_range;
  std::vector<std::pair<double, std::string>> hlines;  ///< horizontal markers (value, label), e.g. stroke limits
  // bar
  std::vector<std::string> quantities;
  SourceLocation where;
};

struct Study {
  std::filesystem::path file;  ///< the study file as given
  std::string name;
  std::string title;
  std::string description;
  std::vector<Variant> variants;
  std::vector<QuantitySpec> quantities;
  std::vector<TableSpec> tables;
  std::vector<FigureSpec> figures;
  const QuantitySpec* quantity(const std::string& name) const;
  const Variant* variant(const std::string& name) const;
};

/// Reads, expands and validates a study file; `overrides` are --set assignments
/// applied to the study document itself. Throws InputError (file:line: key: ...).
Study parse_study(const std::filesystem::path& file, const std::vector<std::string>& overrides = {});
/// Same from text (tests); relative paths resolve against `base_dir`.
Study parse_study_text(const std::string& text, const std::string& name, const std::filesystem::path& base_dir);

/// Glob match with '*' and '?' (whole string).
bool glob_match(const std::string& pattern, const std::string& text);
/// True when `v` matches one of `patterns` (or patterns is empty).
bool selected(const std::vector<std::string>& patterns, const std::string& v);

/// Replaces every {identifier} in `text` by its value; throws InputError at `where`
/// for an identifier that is not in `values`.
std::string substitute(const std::string& text, const std::vector<std::pair<std::string, std::string>>& values,
                       const SourceLocation& where);

/// The variant's case file with its overrides applied, as YAML text (what is run).
std::string resolved_case_text(const Variant& v);

/// 64-bit FNV-1a of `text` as 16 hex digits (change detection, not cryptographic).
std::string fnv1a_hex(const std::string& text);

/// What decides whether a variant must run again: resolved case text, tool, arguments
/// and the tool binary's size and modification time, hashed. `tool_stamp` is
/// e.g. "size=123 mtime=456" (empty when the tool is missing).
std::string variant_hash(const Variant& v, const std::string& resolved_case, const std::string& tool_stamp);

}  // namespace coral::report
