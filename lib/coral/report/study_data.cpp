#include "coral/report/study_data.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <limits>

#include "coral/io/csv.hpp"
#include "coral/io/json.hpp"

namespace coral::report {

namespace fs = std::filesystem;

namespace {

bool parse_number(const std::string& s, double& v) {
  if (s.empty()) return false;
  char* end = nullptr;
  v = std::strtod(s.c_str(), &end);
  return end && *end == '\0';
}

/// Follows "a.b[2].c" through a JSON value; returns nullptr with `err` set when a step fails.
const io::Json* json_at(const io::Json& root, const std::string& path, std::string& err) {
  const io::Json* cur = &root;
  size_t i = 0;
  while (i < path.size()) {
    if (path[i] == '.') {
      ++i;
      continue;
    }
    if (path[i] == '[') {
      const size_t close = path.find(']', i);
      if (close == std::string::npos) {
        err = "unclosed [ in path '" + path + "'";
        return nullptr;
      }
      const std::string idx = path.substr(i + 1, close - i - 1);
      double k = 0;
      if (!parse_number(idx, k) || k < 0 || k != std::floor(k)) {
        err = "index '" + idx + "' in path '" + path + "' is not a non-negative integer";
        return nullptr;
      }
      if (!cur->is_array() || static_cast<size_t>(k) >= cur->size()) {
        err = "path '" + path + "': no element [" + idx + "]";
        return nullptr;
      }
      cur = &cur->at(static_cast<size_t>(k));
      i = close + 1;
      continue;
    }
    size_t j = i;
    while (j < path.size() && path[j] != '.' && path[j] != '[') ++j;
    const std::string key = path.substr(i, j - i);
    if (!cur->is_object() || !cur->contains(key)) {
      err = "path '" + path + "': no member '" + key + "'";
      return nullptr;
    }
    cur = &cur->at(key);
    i = j;
  }
  return cur;
}

std::string json_text(const io::Json& j) {
  if (j.is_string()) return j.string();
  if (j.is_number()) return format_significant(j.number(), 15);
  if (j.is_bool()) return j.boolean() ? "true" : "false";
  return j.dump(0);
}

std::string selector_text(const Selector& s) {
  std::string t;
  for (const auto& [k, v] : s) t += (t.empty() ? "" : ", ") + k + "=" + v;
  return t.empty() ? "(all rows)" : t;
}

QuantityValue reduce_values(const QuantitySpec& q, const std::vector<double>& vals, const std::string& what) {
  QuantityValue r;
  if (q.reduce == Reduce::kCount) {
    r.ok = true;
    r.value = q.scale * static_cast<double>(vals.size());
    return r;
  }
  if (vals.empty()) {
    r.error = what + ": no row matches " + selector_text(q.select);
    return r;
  }
  if (q.reduce == Reduce::kSingle && vals.size() != 1) {
    r.error = what + ": " + std::to_string(vals.size()) + " rows match " + selector_text(q.select) +
              " (narrow select, or give reduce: first/max/...)";
    return r;
  }
  double v = vals.front();
  switch (q.reduce) {
    case Reduce::kSingle:
    case Reduce::kFirst: v = vals.front(); break;
    case Reduce::kLast: v = vals.back(); break;
    case Reduce::kMin: for (double x : vals) v = std::min(v, x); break;
    case Reduce::kMax: for (double x : vals) v = std::max(v, x); break;
    case Reduce::kAbsMax: v = 0; for (double x : vals) v = std::max(v, std::abs(x)); break;
    case Reduce::kMean: v = 0; for (double x : vals) v += x / static_cast<double>(vals.size()); break;
    case Reduce::kCount: break;
  }
  if (!std::isfinite(v)) {
    r.error = what + ": value is not finite";
    return r;
  }
  r.ok = true;
  r.value = q.scale * v;
  return r;
}

}  // namespace

bool cell_matches(const std::string& cell, const std::string& wanted) {
  if (cell == wanted) return true;
  // a select value with '*' or '?' is a glob over the cell text (e.g. channel: "fender*.normal_force")
  if (wanted.find_first_of("*?") != std::string::npos) return glob_match(wanted, cell);
  double a = 0, b = 0;
  if (!parse_number(cell, a) || !parse_number(wanted, b)) return false;
  return std::abs(a - b) <= 1e-9 * std::max({1.0, std::abs(a), std::abs(b)});
}

double round_significant(double value, int digits) {
  if (!std::isfinite(value)) return value;
  return std::strtod(format_significant(value, digits).c_str(), nullptr);
}

std::string format_significant(double value, int digits) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.*g", digits, value);
  return buf;
}

std::string format_percent(double value, int decimals) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%+.*f", decimals, value);
  std::string s = buf;
  if (s == "-0" || s.rfind("-0.", 0) == 0) {  // a negative zero after rounding prints as +0
    bool zero = true;
    for (char ch : s.substr(1)) zero = zero && (ch == '0' || ch == '.');
    if (zero) s[0] = '+';
  }
  return s;
}

QuantityValue read_quantity(const QuantitySpec& q, const fs::path& dir) {
  QuantityValue r;
  const fs::path file = dir / q.file;
  if (!fs::exists(file)) {
    r.error = q.file + ": file not written by the tool";
    return r;
  }
  try {
    if (file.extension() == ".json") {
      const io::Json root = io::read_json_file(file.string());
      std::string err;
      const io::Json* node = json_at(root, q.json_path, err);
      if (!node) {
        r.error = q.file + ": " + err;
        return r;
      }
      std::vector<double> vals;
      if (node->is_array() && !q.column.empty()) {
        for (const auto& e : node->array_items()) {
          if (!e.is_object()) continue;
          bool match = true;
          for (const auto& [k, v] : q.select) match = match && e.contains(k) && cell_matches(json_text(e.at(k)), v);
          if (!match) continue;
          if (!e.contains(q.column) || !e.at(q.column).is_number()) {
            r.error = q.file + ": " + q.json_path + ": element without number '" + q.column + "'";
            return r;
          }
          vals.push_back(e.at(q.column).number());
        }
        return reduce_values(q, vals, q.file + ": " + q.json_path);
      }
      if (node->is_object() && !q.column.empty()) {
        if (!node->contains(q.column)) {
          r.error = q.file + ": " + q.json_path + ": no member '" + q.column + "'";
          return r;
        }
        node = &node->at(q.column);
      }
      if (node->is_array()) {
        for (const auto& e : node->array_items())
          if (e.is_number()) vals.push_back(e.number());
        return reduce_values(q, vals, q.file + ": " + q.json_path);
      }
      if (!node->is_number()) {
        r.error = q.file + ": " + q.json_path + " is not a number";
        return r;
      }
      return reduce_values(q, {node->number()}, q.file + ": " + q.json_path);
    }
    const io::CsvTable t = io::read_csv(file.string());
    std::vector<size_t> sel;
    for (const auto& [k, v] : q.select) {
      size_t c = 0;
      try {
        c = t.column(k);
      } catch (const std::exception&) {
        r.error = q.file + ": no column '" + k + "' (select)";
        return r;
      }
      sel.push_back(c);
    }
    size_t col = 0;
    if (q.reduce != Reduce::kCount || !q.column.empty()) try {
        col = t.column(q.column);
      } catch (const std::exception&) {
        r.error = q.file + ": no column '" + q.column + "'";
        return r;
      }
    std::vector<double> vals;
    for (const auto& row : t.rows) {
      bool match = true;
      for (size_t s = 0; s < sel.size() && match; ++s)
        match = sel[s] < row.size() && cell_matches(row[sel[s]], q.select[s].second);
      if (!match) continue;
      if (q.reduce == Reduce::kCount && q.column.empty()) {
        vals.push_back(0.0);
        continue;
      }
      double v = 0;
      if (col >= row.size() || !parse_number(row[col], v)) {
        r.error = q.file + ": column '" + q.column + "' holds '" + (col < row.size() ? row[col] : "") +
                  "', not a number, in a row matching " + selector_text(q.select);
        return r;
      }
      vals.push_back(v);
    }
    return reduce_values(q, vals, q.file);
  } catch (const std::exception& e) {
    r.error = q.file + ": " + e.what();
    return r;
  }
}

void read_overlay(const FigureSpec& f, const fs::path& dir, std::vector<double>& x, std::vector<double>& y) {
  x.clear();
  y.clear();
  const fs::path file = dir / f.file;
  if (!fs::exists(file)) throw Error(f.file + ": file not written by the tool");
  const io::CsvTable t = io::read_csv(file.string());
  auto column = [&](const std::string& name) {
    try {
      return t.column(name);
    } catch (const std::exception&) {
      throw Error(f.file + ": no column '" + name + "'");
    }
  };
  std::vector<size_t> sel;
  for (const auto& s : f.select) sel.push_back(column(s.first));
  const size_t cx = column(f.x_column), cy = column(f.y_column);
  const double nan = std::numeric_limits<double>::quiet_NaN();
  for (const auto& row : t.rows) {
    bool match = true;
    for (size_t s = 0; s < sel.size() && match; ++s)
      match = sel[s] < row.size() && cell_matches(row[sel[s]], f.select[s].second);
    if (!match) continue;
    double a = nan, b = nan;
    double tmp = 0;
    if (cx < row.size() && parse_number(row[cx], tmp)) a = tmp;
    if (cy < row.size() && parse_number(row[cy], tmp)) b = tmp;
    x.push_back(f.x_scale * a);
    y.push_back(f.y_scale * b);
  }
  if (x.empty()) throw Error(f.file + ": no row matches " + selector_text(f.select));
}

}  // namespace coral::report
