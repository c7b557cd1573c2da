#pragma once
/// CSV writing (RFC 4180 quoting, numbers with 10 significant digits) and a
/// small reader for tests and tools that read CORAL's own CSVs back.
#include <ostream>
#include <string>
#include <variant>
#include <vector>

namespace coral::io {

/// Writes rows of mixed text/number cells to a stream.
class CsvWriter {
 public:
  using Cell = std::variant<std::string, double, long>;
  CsvWriter(std::ostream& out, const std::vector<std::string>& header);
  void row(const std::vector<Cell>& cells);
  size_t columns() const { return ncols_; }

 private:
  std::ostream& out_;
  size_t ncols_;
};

/// A CSV table read into memory: header and rows of text cells.
struct CsvTable {
  std::vector<std::string> header;
  std::vector<std::vector<std::string>> rows;
  /// Index of a column; throws std::out_of_range naming it when absent.
  size_t column(const std::string& name) const;
  /// Numeric value of a cell; throws std::invalid_argument when not a number.
  double number(size_t row, const std::string& col) const;
};
/// Reads a CSV file (quoted fields supported). Throws InputError with the line on malformed rows.
CsvTable read_csv(const std::string& path);

std::string csv_escape(const std::string& s);

}  // namespace coral::io
