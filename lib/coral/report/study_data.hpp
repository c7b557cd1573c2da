#pragma once
/// Reading what a study compares out of one variant's output folder: quantities
/// (a number from a CSV row/column or a JSON path, with selectors and reductions)
/// and the x–y columns of overlay figures.
#include <filesystem>
#include <string>
#include <vector>

#include "coral/report/study.hpp"

namespace coral::report {

/// A quantity of one variant: a finite value, or a reason why there is none.
struct QuantityValue {
  bool ok = false;
  double value = 0.0;  ///< scale * raw [the quantity's unit]
  std::string error;   ///< e.g. "statistics.csv: no row with channel=heave"
};

/// Reads `q` from the variant output folder `dir`. Never throws for missing or
/// malformed data: the reason goes into QuantityValue::error.
QuantityValue read_quantity(const QuantitySpec& q, const std::filesystem::path& dir);

/// x and y columns (scaled) of the rows of `dir/f.file` matching f.select; throws
/// coral::Error with the reason when the file or a column is missing.
void read_overlay(const FigureSpec& f, const std::filesystem::path& dir, std::vector<double>& x,
                  std::vector<double>& y);

/// True when a cell equals a selector value: as text, or as numbers within 1e-9 relative.
bool cell_matches(const std::string& cell, const std::string& wanted);

/// `value` printed with `digits` significant digits and read back: the number a table
/// shows is the number summary.json stores.
double round_significant(double value, int digits);
/// The text of round_significant (printf %.*g).
std::string format_significant(double value, int digits);
/// `value` with `decimals` decimals and an explicit sign ("+12.3", "-0.4").
std::string format_percent(double value, int decimals);

}  // namespace coral::report
