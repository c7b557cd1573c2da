#include "coral/io/yaml_node.hpp"

#include <cctype>
#include <cmath>
#include <fstream>
#include <sstream>

#include "coral/core/log.hpp"
#include "coral/core/text.hpp"

namespace coral::io {

namespace {
std::string child_path(const std::string& parent, std::string_view key) {
  return parent.empty() ? std::string(key) : parent + "." + std::string(key);
}
std::string show(double v, const std::string& unit) {
  return format_number(v, 6) + (unit.empty() ? "" : " " + unit);
}
/// True when `path` is `p` or lies below it (`p.x`, `p[3]`).
bool is_under(const std::string& path, const std::string& p) {
  return path == p || (path.size() > p.size() && path.compare(0, p.size(), p) == 0 &&
                       (path[p.size()] == '.' || path[p.size()] == '['));
}
/// Location of a key path: "--set" when a --set override supplied it (the line numbers of
/// such nodes refer to the override text, not to the case file), else file and line.
SourceLocation locate(const CaseDocument& doc, const std::string& path, int line) {
  for (const auto& p : doc.overridden_paths)
    if (is_under(path, p)) return {"--set", 0, path};
  return {doc.display_name, line, path};
}
std::string lower(std::string s) {
  for (char& c : s) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return s;
}
}  // namespace

CaseNode::CaseNode(std::shared_ptr<const CaseDocument> doc, YAML::Node node, std::string path, int parent_line)
    : doc_(std::move(doc)), node_(std::move(node)), path_(std::move(path)), parent_line_(parent_line) {}

CaseNode CaseNode::load_file(const std::filesystem::path& file) {
  auto doc = std::make_shared<CaseDocument>();
  doc->file = file;
  doc->display_name = file.filename().string();
  std::error_code ec;
  if (std::filesystem::is_directory(file, ec)) throw InputError({file.string(), 0, ""}, "is a folder, not a case file");
  std::ifstream in(file);
  if (!in) throw InputError({file.string(), 0, ""}, "cannot open case file");
  try {
    doc->root = YAML::Load(in);
  } catch (const YAML::Exception& e) {
    throw InputError({doc->display_name, e.mark.is_null() ? 0 : e.mark.line + 1, ""}, "YAML syntax error: " + e.msg);
  }
  if (!doc->root.IsMap()) throw InputError({doc->display_name, 1, ""}, "a case file must be a YAML mapping of sections");
  return CaseNode(doc, doc->root, "", 1);
}

CaseNode CaseNode::load_string(const std::string& text, const std::string& name) {
  auto doc = std::make_shared<CaseDocument>();
  doc->file = name;
  doc->display_name = name;
  try {
    doc->root = YAML::Load(text);
  } catch (const YAML::Exception& e) {
    throw InputError({name, e.mark.is_null() ? 0 : e.mark.line + 1, ""}, "YAML syntax error: " + e.msg);
  }
  return CaseNode(doc, doc->root, "", 1);
}

int CaseNode::line() const {
  if (node_.IsDefined()) {
    YAML::Mark m = node_.Mark();
    if (!m.is_null()) return m.line + 1;
  }
  return parent_line_;
}

SourceLocation CaseNode::where() const { return locate(*doc_, path_, line()); }

void CaseNode::fail(const std::string& message) const { throw InputError(where(), message); }

void CaseNode::warn(const std::string& message) const { log::warning(where().str() + ": " + message); }

bool CaseNode::has(std::string_view key) const {
  if (!node_.IsMap()) return false;
  const YAML::Node& n = node_;
  YAML::Node c = n[std::string(key)];
  return c.IsDefined() && !c.IsNull();
}

CaseNode CaseNode::operator[](std::string_view key) const {
  if (node_.IsDefined() && !node_.IsNull() && !node_.IsMap()) fail("expected a mapping (key: value pairs)");
  const YAML::Node& n = node_;
  YAML::Node c = node_.IsMap() ? n[std::string(key)] : YAML::Node(YAML::NodeType::Undefined);
  return CaseNode(doc_, c, child_path(path_, key), line());
}

CaseNode CaseNode::required(std::string_view key) const {
  CaseNode c = (*this)[key];
  if (!c.defined()) throw InputError(locate(*doc_, c.path(), line()), "required key is missing");
  return c;
}

size_t CaseNode::size() const { return node_.IsSequence() ? node_.size() : 0; }

CaseNode CaseNode::at(size_t i) const {
  if (!node_.IsSequence()) fail("expected a list");
  const YAML::Node& n = node_;
  return CaseNode(doc_, n[i], path_ + "[" + std::to_string(i) + "]", line());
}

std::vector<CaseNode> CaseNode::items() const {
  std::vector<CaseNode> out;
  if (!defined()) return out;
  if (!node_.IsSequence()) fail("expected a list");
  for (size_t i = 0; i < node_.size(); ++i) out.push_back(at(i));
  return out;
}

std::vector<std::string> CaseNode::keys() const {
  std::vector<std::string> out;
  if (!node_.IsMap()) return out;
  for (auto it = node_.begin(); it != node_.end(); ++it) out.push_back(it->first.Scalar());
  return out;
}

void CaseNode::allow_keys(std::initializer_list<std::string_view> allowed) const {
  std::vector<std::string> v(allowed.begin(), allowed.end());
  allow_keys(v);
}

void CaseNode::allow_keys(const std::vector<std::string>& allowed) const {
  if (!defined()) return;
  if (!node_.IsMap()) fail("expected a mapping (key: value pairs)");
  auto key_line = [&](const YAML::Node& k) { return k.Mark().is_null() ? line() : k.Mark().line + 1; };
  // yaml-cpp keeps duplicate keys and reads the first one: reject them
  for (auto it = node_.begin(); it != node_.end(); ++it)
    for (auto jt = node_.begin(); jt != it; ++jt)
      if (jt->first.Scalar() == it->first.Scalar())
        throw InputError(locate(*doc_, child_path(path_, it->first.Scalar()), key_line(it->first)),
                         "duplicate key '" + it->first.Scalar() + "' (first given at line " +
                             std::to_string(key_line(jt->first)) + ")");
  for (auto it = node_.begin(); it != node_.end(); ++it) {
    const std::string key = it->first.Scalar();
    bool ok = false;
    for (const auto& a : allowed) ok = ok || a == key;
    if (ok) continue;
    std::string msg = "unknown key '" + key + "'";
    std::string hint = closest_match(key, allowed);
    if (!hint.empty()) msg += "; did you mean '" + hint + "'?";
    else {
      msg += "; valid keys here:";
      for (const auto& a : allowed) msg += " " + a;
    }
    throw InputError(locate(*doc_, child_path(path_, key), key_line(it->first)), msg);
  }
}

std::string CaseNode::str() const {
  if (!defined()) fail("required value is missing");
  if (!node_.IsScalar()) fail("expected a single value");
  return node_.Scalar();
}

bool CaseNode::boolean() const {
  std::string s = str();
  const std::string l = lower(s);  // YAML spells True, TRUE, Yes, ...
  if (l == "true" || l == "yes" || l == "on") return true;
  if (l == "false" || l == "no" || l == "off") return false;
  fail("expected true or false (got '" + s + "')");
}

long CaseNode::integer() const {
  std::string s = str();
  auto v = parse_number(s);
  if (!v || *v != std::floor(*v) || std::abs(*v) > 9.0e15) fail("expected an integer (got '" + s + "')");
  return static_cast<long>(*v);
}

double CaseNode::number() const {
  std::string s = str();
  auto v = parse_number(s);
  if (!v) fail("expected a number (got '" + s + "')");
  return *v;
}

double CaseNode::quantity(const Dimension& d, double plain_scale) const {
  std::string s = str();
  try {
    return parse_quantity_as(s, d, plain_scale);
  } catch (const std::invalid_argument& e) {
    fail(e.what());
  }
}

double CaseNode::degrees() const { return quantity(dim::angle, kDegToRad) * kRadToDeg; }

std::filesystem::path CaseNode::file_path() const {
  std::filesystem::path p = str();
  if (p.is_absolute()) return p;
  return doc_->file.parent_path() / p;
}

double CaseNode::quantity_or(std::string_view key, const Dimension& d, double def) const {
  CaseNode c = (*this)[key];
  return c.defined() ? c.quantity(d) : def;
}
double CaseNode::number_or(std::string_view key, double def) const {
  CaseNode c = (*this)[key];
  return c.defined() ? c.number() : def;
}
long CaseNode::integer_or(std::string_view key, long def) const {
  CaseNode c = (*this)[key];
  return c.defined() ? c.integer() : def;
}
bool CaseNode::boolean_or(std::string_view key, bool def) const {
  CaseNode c = (*this)[key];
  return c.defined() ? c.boolean() : def;
}
std::string CaseNode::str_or(std::string_view key, const std::string& def) const {
  CaseNode c = (*this)[key];
  return c.defined() ? c.str() : def;
}

std::vector<double> CaseNode::quantities(const Dimension& d, size_t expected_size) const {
  if (!node_.IsSequence()) fail(expected_size ? "expected a list of " + std::to_string(expected_size) + " values"
                                              : "expected a list of values");
  if (expected_size && node_.size() != expected_size)
    fail("expected " + std::to_string(expected_size) + " values (got " + std::to_string(node_.size()) + ")");
  std::vector<double> v;
  for (size_t i = 0; i < node_.size(); ++i) v.push_back(at(i).quantity(d));
  return v;
}

Vec3 CaseNode::vec3(const Dimension& d) const {
  auto v = quantities(d, 3);
  return {v[0], v[1], v[2]};
}

MatX CaseNode::matrix(size_t rows, size_t cols, const Dimension& d) const {
  if (!node_.IsSequence() || node_.size() != rows)
    fail("expected a " + std::to_string(rows) + "x" + std::to_string(cols) + " matrix as a list of " +
         std::to_string(rows) + " rows");
  MatX m(rows, cols);
  for (size_t i = 0; i < rows; ++i) {
    auto r = at(i).quantities(d, cols);
    for (size_t j = 0; j < cols; ++j) m(i, j) = r[j];
  }
  return m;
}

double CaseNode::positive(double v, const std::string& unit) const {
  if (!(v > 0.0)) fail("must be > 0 (got " + show(v, unit) + ")");
  return v;
}
double CaseNode::non_negative(double v, const std::string& unit) const {
  if (!(v >= 0.0)) fail("must be >= 0 (got " + show(v, unit) + ")");
  return v;
}
double CaseNode::in_range(double v, double lo, double hi, const std::string& unit) const {
  if (!(v >= lo && v <= hi))
    fail("must be in [" + format_number(lo, 6) + ", " + format_number(hi, 6) + "] (got " + show(v, unit) + ")");
  return v;
}

// ---------------------------------------------------------------- overrides

std::string apply_override(YAML::Node root, const std::string& assignment) {
  const SourceLocation where{"--set", 0, assignment};
  size_t eq = assignment.find('=');
  if (eq == std::string::npos || eq == 0) throw InputError(where, "expected key.path=value");
  std::string path = assignment.substr(0, eq);
  std::string value_text = assignment.substr(eq + 1);
  YAML::Node value;
  try {
    value = YAML::Load(value_text);
  } catch (const YAML::Exception& e) {
    throw InputError(where, "value is not valid YAML: " + e.msg);
  }
  // split path into segments: names and [index]
  struct Seg {
    std::string key;
    long index = -1;
  };
  std::vector<Seg> segs;
  size_t i = 0;
  while (i < path.size()) {
    if (path[i] == '.') {
      ++i;
      continue;
    }
    if (path[i] == '[') {
      size_t close = path.find(']', i);
      if (close == std::string::npos) throw InputError(where, "missing ']' in key path");
      auto idx = parse_number(path.substr(i + 1, close - i - 1));
      if (!idx || *idx < 0 || *idx != std::floor(*idx)) throw InputError(where, "bad list index in key path");
      segs.push_back({"", static_cast<long>(*idx)});
      i = close + 1;
      continue;
    }
    size_t j = i;
    while (j < path.size() && path[j] != '.' && path[j] != '[') ++j;
    segs.push_back({path.substr(i, j - i), -1});
    i = j;
  }
  if (segs.empty()) throw InputError(where, "empty key path");
  std::string normalised;
  for (const auto& g : segs)
    normalised += g.index >= 0 ? "[" + std::to_string(g.index) + "]" : (normalised.empty() ? "" : ".") + g.key;
  // yaml-cpp nodes are handles: walk down by reassigning a handle (no copies of data)
  std::vector<YAML::Node> chain{root};
  std::string walked;
  for (size_t s = 0; s + 1 < segs.size(); ++s) {
    YAML::Node cur = chain.back();
    const Seg& g = segs[s];
    if (g.index >= 0) {
      walked += "[" + std::to_string(g.index) + "]";
      if (!cur.IsSequence() || static_cast<size_t>(g.index) >= cur.size())
        throw InputError(where, "'" + walked + "' is not an element of an existing list");
      chain.push_back(cur[static_cast<size_t>(g.index)]);
    } else {
      if (cur.IsSequence())
        throw InputError(where, "'" + walked + "' is a list: give an index, e.g. " + walked + "[0]." + g.key);
      const std::string parent = walked;
      walked += (walked.empty() ? "" : ".") + g.key;
      if (!cur.IsMap() && !cur.IsNull() && cur.IsDefined())
        throw InputError(where, "'" + parent + "' is a single value, not a mapping: cannot set '" + walked + "'");
      YAML::Node next = cur[g.key];
      if (!next.IsDefined() || next.IsNull()) {
        // create what the next segment needs: a list for "[i]" (appended at [0]), else a mapping
        cur[g.key] = YAML::Node(segs[s + 1].index >= 0 ? YAML::NodeType::Sequence : YAML::NodeType::Map);
        next = cur[g.key];
      }
      chain.push_back(next);
    }
  }
  YAML::Node parent = chain.back();
  const Seg& last = segs.back();
  if (last.index >= 0) {
    if (!parent.IsSequence() || static_cast<size_t>(last.index) > parent.size())
      throw InputError(where, "list index " + std::to_string(last.index) + " is out of range");
    if (static_cast<size_t>(last.index) == parent.size()) parent.push_back(value);
    else parent[static_cast<size_t>(last.index)] = value;
  } else {
    if (parent.IsSequence())
      throw InputError(where, "'" + walked + "' is a list: give an index, e.g. " + walked + "[0]." + last.key);
    if (parent.IsDefined() && !parent.IsNull() && !parent.IsMap())
      throw InputError(where, "'" + walked + "' is a single value, not a mapping: cannot set '" + last.key + "'");
    parent[last.key] = value;
  }
  return normalised;
}

CaseNode load_case(const std::filesystem::path& file, const std::vector<std::string>& overrides) {
  CaseNode c = CaseNode::load_file(file);
  auto& doc = const_cast<CaseDocument&>(c.document());  // the document is still private to this call
  for (const auto& o : overrides) doc.overridden_paths.push_back(apply_override(doc.root, o));
  return c;
}

}  // namespace coral::io
