#include "coral/io/csv.hpp"

#include <fstream>
#include <stdexcept>

#include "coral/core/error.hpp"
#include "coral/core/text.hpp"
#include "coral/core/units.hpp"

namespace coral::io {

std::string csv_escape(const std::string& s) {
  if (s.find_first_of(",\"\n\r") == std::string::npos) return s;
  std::string o = "\"";
  for (char c : s) {
    if (c == '"') o += '"';
    o += c;
  }
  return o + "\"";
}

CsvWriter::CsvWriter(std::ostream& out, const std::vector<std::string>& header) : out_(out), ncols_(header.size()) {
  for (size_t i = 0; i < header.size(); ++i) out_ << (i ? "," : "") << csv_escape(header[i]);
  out_ << '\n';
}

void CsvWriter::row(const std::vector<Cell>& cells) {
  if (cells.size() != ncols_) throw std::logic_error("CsvWriter: row has wrong number of cells");
  for (size_t i = 0; i < cells.size(); ++i) {
    if (i) out_ << ',';
    if (auto s = std::get_if<std::string>(&cells[i])) out_ << csv_escape(*s);
    else if (auto d = std::get_if<double>(&cells[i])) out_ << format_number(*d, 10);
    else out_ << std::get<long>(cells[i]);
  }
  out_ << '\n';
}

size_t CsvTable::column(const std::string& name) const {
  for (size_t i = 0; i < header.size(); ++i)
    if (header[i] == name) return i;
  throw std::out_of_range("no column '" + name + "'");
}

double CsvTable::number(size_t row, const std::string& col) const {
  const std::string& s = rows.at(row).at(column(col));
  auto v = parse_number(s);
  if (!v) throw std::invalid_argument("cell '" + s + "' of column " + col + " is not a number");
  return *v;
}

namespace {
std::vector<std::string> split_csv_line(const std::string& line, bool& ok) {
  std::vector<std::string> cells;
  std::string cur;
  bool quoted = false;
  ok = true;
  for (size_t i = 0; i < line.size(); ++i) {
    char c = line[i];
    if (quoted) {
      if (c == '"') {
        if (i + 1 < line.size() && line[i + 1] == '"') {
          cur += '"';
          ++i;
        } else quoted = false;
      } else cur += c;
    } else if (c == '"') quoted = true;
    else if (c == ',') {
      cells.push_back(cur);
      cur.clear();
    } else if (c != '\r') cur += c;
  }
  if (quoted) ok = false;
  cells.push_back(cur);
  return cells;
}
}  // namespace

CsvTable read_csv(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw InputError({path, 0, ""}, "cannot open CSV file");
  CsvTable t;
  std::string line;
  int n = 0;
  bool ok = true;
  while (std::getline(in, line)) {
    ++n;
    if (line.empty()) continue;
    const int first = n;
    auto cells = split_csv_line(line, ok);
    // a quoted field may hold line breaks (RFC 4180): join the following lines
    std::string next;
    while (!ok && std::getline(in, next)) {
      ++n;
      line += '\n';
      line += next;
      cells = split_csv_line(line, ok);
    }
    if (!ok) throw InputError({path, first, ""}, "unterminated quoted field");
    if (t.header.empty()) {
      t.header = cells;
      continue;
    }
    if (cells.size() != t.header.size())
      throw InputError({path, first, ""}, "expected " + std::to_string(t.header.size()) + " columns, got " +
                                          std::to_string(cells.size()));
    t.rows.push_back(std::move(cells));
  }
  return t;
}

}  // namespace coral::io
