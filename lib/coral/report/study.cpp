#include "coral/report/study.hpp"

#include <yaml-cpp/yaml.h>

#include <cctype>
#include <cstdint>
#include <cstdio>
#include <set>

#include "coral/io/yaml_node.hpp"
#include "coral/report/figure.hpp"

namespace coral::report {

namespace fs = std::filesystem;
using Pairs = std::vector<std::pair<std::string, std::string>>;

std::string to_string(Reduce r) {
  switch (r) {
    case Reduce::kSingle: return "single";
    case Reduce::kFirst: return "first";
    case Reduce::kLast: return "last";
    case Reduce::kMin: return "min";
    case Reduce::kMax: return "max";
    case Reduce::kAbsMax: return "abs_max";
    case Reduce::kMean: return "mean";
    case Reduce::kCount: return "count";
  }
  return "single";
}

const QuantitySpec* Study::quantity(const std::string& n) const {
  for (const auto& q : quantities)
    if (q.name == n) return &q;
  return nullptr;
}
const Variant* Study::variant(const std::string& n) const {
  for (const auto& v : variants)
    if (v.name == n) return &v;
  return nullptr;
}

bool glob_match(const std::string& p, const std::string& t) {
  size_t pi = 0, ti = 0, star = std::string::npos, mark = 0;
  while (ti < t.size()) {
    if (pi < p.size() && (p[pi] == '?' || p[pi] == t[ti])) {
      ++pi, ++ti;
    } else if (pi < p.size() && p[pi] == '*') {
      star = pi++, mark = ti;
    } else if (star != std::string::npos) {
      pi = star + 1, ti = ++mark;
    } else {
      return false;
    }
  }
  while (pi < p.size() && p[pi] == '*') ++pi;
  return pi == p.size();
}

bool selected(const std::vector<std::string>& patterns, const std::string& v) {
  if (patterns.empty()) return true;
  for (const auto& p : patterns)
    if (glob_match(p, v)) return true;
  return false;
}

std::string substitute(const std::string& text, const Pairs& values, const SourceLocation& where) {
  std::string out;
  for (size_t i = 0; i < text.size(); ++i) {
    if (text[i] == '{') {
      size_t j = i + 1;
      while (j < text.size() && (std::isalnum(static_cast<unsigned char>(text[j])) || text[j] == '_')) ++j;
      if (j < text.size() && text[j] == '}' && j > i + 1 && !std::isdigit(static_cast<unsigned char>(text[i + 1]))) {
        const std::string id = text.substr(i + 1, j - i - 1);
        bool found = false;
        for (const auto& [k, v] : values)
          if (k == id) out += v, found = true;
        if (!found) {
          std::string known;
          for (const auto& [k, v] : values) known += (known.empty() ? "" : ", ") + k;
          throw InputError(where, "placeholder {" + id + "} in '" + text + "' is not an axis of this variant (axes: " +
                                      (known.empty() ? "none" : known) + ")");
        }
        i = j;
        continue;
      }
    }
    out += text[i];
  }
  return out;
}

std::string resolved_case_text(const Variant& v) {
  io::CaseNode c = io::load_case(v.case_file, v.overrides);
  YAML::Emitter e;
  e << c.document().root;
  return std::string(e.c_str()) + "\n";
}

std::string fnv1a_hex(const std::string& text) {
  std::uint64_t h = 14695981039346656037ULL;
  for (unsigned char ch : text) {
    h ^= ch;
    h *= 1099511628211ULL;
  }
  char buf[17];
  std::snprintf(buf, sizeof buf, "%016llx", static_cast<unsigned long long>(h));
  return buf;
}

std::string variant_hash(const Variant& v, const std::string& resolved_case, const std::string& tool_stamp) {
  std::string s = "case\n" + resolved_case + "\ntool\n" + v.tool + "\n" + tool_stamp + "\nargs\n";
  for (const auto& a : v.arguments) s += a + '\n';
  return fnv1a_hex(s);
}

namespace {

/// One axis value of a matrix (or the fields of a single variant entry).
struct Part {
  std::string value;
  Pairs set;  ///< key -> value text (templates)
  std::string case_file;
  std::string tool;
  std::vector<std::string> arguments;
  SourceLocation where;
};

std::string yaml_text(const io::CaseNode& n) {
  if (n.is_scalar()) return n.yaml().Scalar();
  YAML::Emitter e;
  e << YAML::Flow << n.yaml();
  return e.c_str();
}

Pairs read_set(const io::CaseNode& n) {
  Pairs out;
  if (!n.defined()) return out;
  if (n.is_map()) {
    for (const auto& k : n.keys()) out.emplace_back(k, yaml_text(n[k]));
  } else if (n.is_sequence()) {
    for (const auto& it : n.items()) {
      const std::string s = it.str();
      const auto eq = s.find('=');
      if (eq == std::string::npos || eq == 0) it.fail("expected key.path=value");
      out.emplace_back(s.substr(0, eq), s.substr(eq + 1));
    }
  } else {
    n.fail("expected a map {key.path: value} or a list of \"key.path=value\"");
  }
  return out;
}

std::vector<std::string> read_strings(const io::CaseNode& n) {
  std::vector<std::string> out;
  if (!n.defined()) return out;
  if (n.is_scalar()) return {n.str()};
  for (const auto& it : n.items()) out.push_back(it.str());
  return out;
}

Part read_part(const io::CaseNode& n) {
  Part p;
  p.where = n.where();
  p.set = read_set(n["set"]);
  p.case_file = n.str_or("case", "");
  p.tool = n.str_or("tool", "");
  p.arguments = read_strings(n["arguments"]);
  return p;
}

Selector read_selector(const io::CaseNode& n) {
  Selector s;
  if (!n.defined()) return s;
  if (!n.is_map()) n.fail("expected a map {column: value}");
  for (const auto& k : n.keys()) s.emplace_back(k, n[k].str());
  return s;
}

void check_name(const io::CaseNode& n, const std::string& name, const char* what) {
  if (name.empty()) n.fail(std::string(what) + " name is empty");
  for (char ch : name)
    if (!(std::isalnum(static_cast<unsigned char>(ch)) || ch == '-' || ch == '_' || ch == '.'))
      n.fail(std::string(what) + " name '" + name + "' may only use letters, digits, '-', '_' and '.'");
  if (name[0] == '.') n.fail(std::string(what) + " name '" + name + "' must not start with '.'");
}

void check_tool(const io::CaseNode& n, const std::string& tool) {
  if (tool.rfind("coral-", 0) != 0 || tool.size() < 7 || tool.find('/') != std::string::npos)
    n.fail("tool '" + tool + "' is not a coral-* tool name (e.g. coral-rao, coral-sim)");
}

fs::path resolve(const fs::path& base_dir, const std::string& p) {
  fs::path f(p);
  return fs::absolute(f.is_absolute() ? f : base_dir / f).lexically_normal();
}

struct Defaults {
  fs::path base_dir;
  std::string base_case;
  std::string tool;
  std::vector<std::string> arguments;
  Pairs set;
};

Variant make_variant(const Defaults& d, const io::CaseNode& entry, const std::string& name_template,
                     const Part& top, const std::vector<const Part*>& axis_parts, const Pairs& axes) {
  Variant v;
  v.where = entry.where();
  v.axes = axes;
  v.name = substitute(name_template, axes, v.where);
  check_name(entry, v.name, "variant");
  std::string case_file = d.base_case, tool = d.tool;
  if (!top.case_file.empty()) case_file = top.case_file;
  if (!top.tool.empty()) tool = top.tool;
  for (const Part* p : axis_parts) {
    if (!p->case_file.empty()) case_file = p->case_file;
    if (!p->tool.empty()) tool = p->tool;
  }
  case_file = substitute(case_file, axes, v.where);
  if (case_file.empty()) entry.fail("variant '" + v.name + "' has no case file (give base_case or case)");
  v.case_file = resolve(d.base_dir, case_file);
  v.tool = substitute(tool, axes, v.where);
  if (v.tool.empty()) entry.fail("variant '" + v.name + "' has no tool (give tool at the top or in the variant)");
  check_tool(entry, v.tool);
  auto add_set = [&](const Pairs& s, const SourceLocation& w) {
    for (const auto& [k, val] : s) v.overrides.push_back(substitute(k, axes, w) + "=" + substitute(val, axes, w));
  };
  add_set(d.set, v.where);
  add_set(top.set, top.where);
  for (const Part* p : axis_parts) add_set(p->set, p->where);
  for (const auto& a : d.arguments) v.arguments.push_back(substitute(a, axes, v.where));
  for (const auto& a : top.arguments) v.arguments.push_back(substitute(a, axes, v.where));
  for (const Part* p : axis_parts)
    for (const auto& a : p->arguments) v.arguments.push_back(substitute(a, axes, p->where));
  for (const auto& a : v.arguments)
    if (a == "-o" || a == "--output" || a.rfind("--output=", 0) == 0)
      entry.fail("variant '" + v.name + "': arguments must not choose the output folder (coral-report does)");
  return v;
}

void expand_entry(const Defaults& d, const io::CaseNode& e, std::vector<Variant>& out) {
  e.allow_keys({"name", "case", "set", "tool", "arguments", "matrix", "tags"});
  const Part top = read_part(e);
  if (!e.has("matrix")) {
    Pairs tags;
    if (e.has("tags")) {
      const auto t = e["tags"];
      if (!t.is_map()) t.fail("expected a map {axis: value}");
      for (const auto& k : t.keys()) tags.emplace_back(k, t[k].str());
    }
    out.push_back(make_variant(d, e, e.required("name").str(), top, {}, tags));
    return;
  }
  if (e.has("tags")) e["tags"].fail("tags are for single variants; a matrix entry names its axes in matrix");
  const auto m = e["matrix"];
  if (!m.is_map() || m.keys().empty()) m.fail("expected a map {axis: [values]} with at least one axis");
  std::vector<std::string> names;
  std::vector<std::vector<Part>> axes;
  for (const auto& k : m.keys()) {
    const auto a = m[k];
    std::vector<Part> parts;
    if (a.is_sequence()) {
      for (const auto& it : a.items()) {
        if (!it.is_scalar()) it.fail("axis values are scalars (or give the axis as a map value: {set: ...})");
        Part p;
        p.value = it.str();
        p.where = it.where();
        parts.push_back(p);
      }
    } else if (a.is_map()) {
      for (const auto& val : a.keys()) {
        const auto pn = a[val];
        Part p;
        if (pn.defined()) {
          pn.allow_keys({"set", "case", "tool", "arguments"});
          p = read_part(pn);
        } else {
          p.where = pn.where();
        }
        p.value = val;
        parts.push_back(p);
      }
    } else {
      a.fail("expected a list of values or a map {value: {set, case, tool, arguments}}");
    }
    if (parts.empty()) a.fail("axis '" + k + "' has no values");
    names.push_back(k);
    axes.push_back(std::move(parts));
  }
  std::string name_template = e.str_or("name", "");
  if (name_template.empty())
    for (const auto& n : names) name_template += (name_template.empty() ? "{" : "-{") + n + "}";
  std::vector<size_t> idx(axes.size(), 0);
  while (true) {
    Pairs values;
    std::vector<const Part*> parts;
    for (size_t a = 0; a < axes.size(); ++a) {
      values.emplace_back(names[a], axes[a][idx[a]].value);
      parts.push_back(&axes[a][idx[a]]);
    }
    out.push_back(make_variant(d, e, name_template, top, parts, values));
    size_t a = axes.size();
    while (a > 0 && ++idx[a - 1] == axes[a - 1].size()) idx[--a] = 0;
    if (a == 0) break;
  }
}

Reduce parse_reduce(const io::CaseNode& n) {
  const std::string s = n.str();
  for (Reduce r : {Reduce::kSingle, Reduce::kFirst, Reduce::kLast, Reduce::kMin, Reduce::kMax, Reduce::kAbsMax,
                   Reduce::kMean, Reduce::kCount})
    if (to_string(r) == s) return r;
  n.fail("'" + s + "' is not one of: single first last min max abs_max mean count");
}

std::optional<std::pair<double, double>> read_range(const io::CaseNode& n) {
  if (!n.defined()) return std::nullopt;
  if (!n.is_sequence() || n.size() != 2) n.fail("expected [min, max]");
  const double a = n.at(0).number(), b = n.at(1).number();
  if (!(a < b)) n.fail("min must be < max");
  return std::make_pair(a, b);
}

void check_relative(const io::CaseNode& n, const std::string& f) {
  if (f.empty() || fs::path(f).is_absolute() || f.find("..") != std::string::npos)
    n.fail("'" + f + "' must be a file name relative to the variant's output folder");
}

QuantitySpec read_quantity(const io::CaseNode& n) {
  n.allow_keys({"name", "label", "unit", "from", "path", "column", "select", "reduce", "scale", "precision", "variants"});
  QuantitySpec q;
  q.where = n.where();
  q.name = n.required("name").str();
  check_name(n["name"], q.name, "quantity");
  q.label = n.str_or("label", q.name);
  q.unit = n.str_or("unit", "");
  q.file = n.required("from").str();
  check_relative(n["from"], q.file);
  q.json_path = n.str_or("path", "");
  q.column = n.str_or("column", "");
  q.select = read_selector(n["select"]);
  if (n.has("reduce")) q.reduce = parse_reduce(n["reduce"]);
  q.scale = n.number_or("scale", 1.0);
  q.precision = static_cast<int>(n.integer_or("precision", 4));
  if (q.precision < 1 || q.precision > 15) n["precision"].fail("must be 1..15 significant digits");
  q.variants = read_strings(n["variants"]);
  const bool json = fs::path(q.file).extension() == ".json";
  if (json && q.json_path.empty()) n.fail("a quantity from a .json file needs path (e.g. natural_periods or bodies[0].mass)");
  if (json && (!q.select.empty() || q.reduce != Reduce::kSingle) && q.column.empty())
    n.fail("select/reduce over a JSON array needs column (the field of each element)");
  if (!json && q.column.empty() && q.reduce != Reduce::kCount) n.fail("a quantity from a CSV file needs column");
  if (!json && !q.json_path.empty()) n["path"].fail("path is for .json files; CSV quantities use select and column");
  return q;
}

TableSpec read_table(const io::CaseNode& n, const Study& s) {
  n.allow_keys({"name", "title", "quantities", "variants", "reference", "difference_decimals"});
  TableSpec t;
  t.where = n.where();
  t.name = n.required("name").str();
  check_name(n["name"], t.name, "table");
  t.title = n.required("title").str();
  for (const auto& it : n.required("quantities").items()) {
    if (!s.quantity(it.str())) it.fail("no quantity named '" + it.str() + "'");
    t.quantities.push_back(it.str());
  }
  if (t.quantities.empty()) n["quantities"].fail("list at least one quantity");
  t.variants = read_strings(n["variants"]);
  t.reference = n.str_or("reference", "");
  if (!t.reference.empty() && t.reference.find('{') == std::string::npos && !s.variant(t.reference))
    n["reference"].fail("no variant named '" + t.reference + "'");
  t.difference_decimals = static_cast<int>(n.integer_or("difference_decimals", 1));
  if (t.difference_decimals < 0 || t.difference_decimals > 6) n["difference_decimals"].fail("must be 0..6");
  return t;
}

FigureSpec read_figure(const io::CaseNode& n, const Study& s) {
  n.allow_keys({"name", "title", "type", "xlabel", "ylabel", "variants", "from", "x", "y", "select", "x_scale",
                "y_scale", "log_x", "log_y", "x_range", "y_range", "markers", "quantities"});
  FigureSpec f;
  f.where = n.where();
  f.name = n.required("name").str();
  check_name(n["name"], f.name, "figure");
  f.title = n.required("title").str();
  const std::string type = n.str_or("type", "overlay");
  if (type == "bar") f.kind = FigureSpec::Kind::kBar;
  else if (type != "overlay") n["type"].fail("'" + type + "' is not one of: overlay bar");
  f.ylabel = n.required("ylabel").str();
  if (!has_unit(f.ylabel)) n["ylabel"].fail("'" + f.ylabel + "' needs a unit in [..] or (..), e.g. \"Heave [m]\"");
  f.variants = read_strings(n["variants"]);
  if (f.kind == FigureSpec::Kind::kBar) {
    f.xlabel = n.str_or("xlabel", "Variant");
    for (const auto& it : n.required("quantities").items()) {
      if (!s.quantity(it.str())) it.fail("no quantity named '" + it.str() + "'");
      f.quantities.push_back(it.str());
    }
    for (const char* k : {"from", "x", "y", "select", "markers", "log_x", "x_range"})
      if (n.has(k)) n[k].fail(std::string(k) + " is for overlay figures");
  } else {
    f.xlabel = n.required("xlabel").str();
    if (!has_unit(f.xlabel)) n["xlabel"].fail("'" + f.xlabel + "' needs a unit in [..] or (..), e.g. \"Time [s]\"");
    f.file = n.required("from").str();
    check_relative(n["from"], f.file);
    f.x_column = n.required("x").str();
    f.y_column = n.required("y").str();
    f.select = read_selector(n["select"]);
    f.x_scale = n.number_or("x_scale", 1.0);
    f.y_scale = n.number_or("y_scale", 1.0);
    f.log_x = n.boolean_or("log_x", false);
    f.log_y = n.boolean_or("log_y", false);
    f.x_range = read_range(n["x_range"]);
    for (const auto& m : n["markers"].items()) {
      m.allow_keys({"y", "label"});
      f.hlines.emplace_back(m.required("y").number(), m.required("label").str());
    }
    if (n.has("quantities")) n["quantities"].fail("quantities are for bar figures");
  }
  f.y_range = read_range(n["y_range"]);
  return f;
}

Study parse_root(const io::CaseNode& r, const fs::path& file, const fs::path& base_dir) {
  if (!r.is_map()) r.fail("a study file is a YAML map (see doc/drafts/coral-report.md)");
  r.allow_keys({"coral_study", "name", "title", "description", "base_case", "tool", "arguments", "set", "variants",
                "quantities", "tables", "figures"});
  if (r.has("coral_study") && r["coral_study"].integer() != 1) r["coral_study"].fail("only version 1 is known");
  Study s;
  s.file = file;
  s.name = r.required("name").str();
  check_name(r["name"], s.name, "study");
  s.title = r.str_or("title", s.name);
  s.description = r.str_or("description", "");
  Defaults d;
  d.base_dir = base_dir;
  d.base_case = r.str_or("base_case", "");
  d.tool = r.str_or("tool", "");
  if (!d.tool.empty()) check_tool(r["tool"], d.tool);
  d.arguments = read_strings(r["arguments"]);
  d.set = read_set(r["set"]);
  const auto vs = r.required("variants");
  if (!vs.is_sequence() || vs.size() == 0) vs.fail("list at least one variant");
  for (const auto& e : vs.items()) expand_entry(d, e, s.variants);
  std::set<std::string> seen;
  for (const auto& v : s.variants)
    if (!seen.insert(v.name).second)
      throw InputError(v.where, "variant name '" + v.name + "' is used twice (names must be unique)");
  for (const auto& q : r["quantities"].items()) {
    s.quantities.push_back(read_quantity(q));
    for (size_t i = 0; i + 1 < s.quantities.size(); ++i)
      if (s.quantities[i].name == s.quantities.back().name) q["name"].fail("quantity name used twice");
  }
  for (const auto& t : r["tables"].items()) s.tables.push_back(read_table(t, s));
  for (const auto& f : r["figures"].items()) {
    s.figures.push_back(read_figure(f, s));
    for (size_t i = 0; i + 1 < s.figures.size(); ++i)
      if (s.figures[i].name == s.figures.back().name) f["name"].fail("figure name used twice");
  }
  for (size_t i = 0; i < s.tables.size(); ++i)
    for (size_t j = 0; j < i; ++j)
      if (s.tables[i].name == s.tables[j].name) throw InputError(s.tables[i].where, "table name used twice");
  return s;
}

}  // namespace

Study parse_study(const fs::path& file, const std::vector<std::string>& overrides) {
  if (!fs::exists(file)) throw InputError({file.string(), 0, ""}, "study file not found");
  io::CaseNode root = io::load_case(file, overrides);
  return parse_root(root, file, fs::absolute(file).parent_path());
}

Study parse_study_text(const std::string& text, const std::string& name, const fs::path& base_dir) {
  return parse_root(io::CaseNode::load_string(text, name), name, base_dir);
}

}  // namespace coral::report
