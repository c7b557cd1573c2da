#include "coral/io/json.hpp"

#include <cctype>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <sstream>
#include <stdexcept>

#include "coral/core/error.hpp"

namespace coral::io {

Json Json::numbers(const std::vector<double>& v) {
  Json j = array();
  for (double d : v) j.push_back(d);
  return j;
}

Json& Json::operator[](const std::string& key) {
  if (is_null()) v_ = Object{};
  auto& o = std::get<Object>(v_);
  for (auto& kv : o)
    if (kv.first == key) return kv.second;
  o.emplace_back(key, Json());
  return o.back().second;
}

const Json& Json::at(const std::string& key) const {
  if (!is_object()) throw std::out_of_range("not a JSON object (looking for '" + key + "')");
  for (const auto& kv : std::get<Object>(v_))
    if (kv.first == key) return kv.second;
  throw std::out_of_range("no key '" + key + "'");
}

bool Json::contains(const std::string& key) const {
  if (!is_object()) return false;
  for (const auto& kv : std::get<Object>(v_))
    if (kv.first == key) return true;
  return false;
}

size_t Json::size() const {
  if (is_array()) return std::get<Array>(v_).size();
  if (is_object()) return std::get<Object>(v_).size();
  return 0;
}

namespace {
void escape(std::string& out, const std::string& s) {
  out += '"';
  for (unsigned char c : s) {
    switch (c) {
      case '"': out += "\\\""; break;
      case '\\': out += "\\\\"; break;
      case '\n': out += "\\n"; break;
      case '\t': out += "\\t"; break;
      case '\r': out += "\\r"; break;
      default:
        if (c < 0x20) {
          char b[8];
          std::snprintf(b, sizeof b, "\\u%04x", c);
          out += b;
        } else out += static_cast<char>(c);
    }
  }
  out += '"';
}
}  // namespace

void Json::dump_to(std::string& out, int indent, int depth) const {
  auto nl = [&](int d) {
    if (indent <= 0) return;
    out += '\n';
    out.append(static_cast<size_t>(indent * d), ' ');
  };
  if (is_null()) out += "null";
  else if (is_bool()) out += boolean() ? "true" : "false";
  else if (is_number()) {
    double d = number();
    if (!std::isfinite(d)) out += "null";
    else {
      char b[32];
      std::snprintf(b, sizeof b, "%.10g", d);
      out += b;
    }
  } else if (is_string()) escape(out, string());
  else if (is_array()) {
    const auto& a = array_items();
    bool flat = true;  // arrays of numbers stay on one line
    for (const auto& e : a) flat = flat && (e.is_number() || e.is_null() || e.is_string());
    out += '[';
    for (size_t i = 0; i < a.size(); ++i) {
      if (i) out += flat ? ", " : ",";
      if (!flat) nl(depth + 1);
      a[i].dump_to(out, indent, depth + 1);
    }
    if (!flat && !a.empty()) nl(depth);
    out += ']';
  } else {
    const auto& o = object_items();
    out += '{';
    for (size_t i = 0; i < o.size(); ++i) {
      if (i) out += ',';
      nl(depth + 1);
      escape(out, o[i].first);
      out += indent > 0 ? ": " : ":";
      o[i].second.dump_to(out, indent, depth + 1);
    }
    if (!o.empty()) nl(depth);
    out += '}';
  }
}

std::string Json::dump(int indent) const {
  std::string s;
  dump_to(s, indent, 0);
  if (indent > 0) s += '\n';
  return s;
}

namespace {
class Parser {
 public:
  explicit Parser(const std::string& t) : t_(t) {}
  Json run() {
    Json j = value();
    ws();
    if (p_ != t_.size()) err("trailing characters");
    return j;
  }

 private:
  const std::string& t_;
  size_t p_ = 0;
  [[noreturn]] void err(const std::string& m) {
    throw std::invalid_argument("JSON parse error at offset " + std::to_string(p_) + ": " + m);
  }
  void ws() {
    while (p_ < t_.size() && (t_[p_] == ' ' || t_[p_] == '\n' || t_[p_] == '\t' || t_[p_] == '\r')) ++p_;
  }
  bool lit(const char* s) {
    size_t n = std::char_traits<char>::length(s);
    if (t_.compare(p_, n, s) == 0) {
      p_ += n;
      return true;
    }
    return false;
  }
  /// Four hex digits of a \u escape.
  unsigned hex4() {
    if (p_ + 4 > t_.size()) err("bad \\u escape");
    unsigned v = 0;
    for (int k = 0; k < 4; ++k) {
      const char h = t_[p_];
      if (!std::isxdigit(static_cast<unsigned char>(h))) err("bad \\u escape");
      v = v * 16 + static_cast<unsigned>(std::isdigit(static_cast<unsigned char>(h)) ? h - '0' : (std::tolower(h) - 'a' + 10));
      ++p_;
    }
    return v;
  }
  std::string str() {
    if (t_[p_] != '"') err("expected string");
    ++p_;
    std::string s;
    while (p_ < t_.size() && t_[p_] != '"') {
      char c = t_[p_++];
      if (c == '\\') {
        if (p_ >= t_.size()) err("bad escape");
        char e = t_[p_++];
        switch (e) {
          case 'n': s += '\n'; break;
          case 't': s += '\t'; break;
          case 'r': s += '\r'; break;
          case 'b': s += '\b'; break;
          case 'f': s += '\f'; break;
          case '"': s += '"'; break;
          case '\\': s += '\\'; break;
          case '/': s += '/'; break;
          case 'u': {
            unsigned cp = hex4();
            if (cp >= 0xD800 && cp <= 0xDBFF) {  // high surrogate: a low one must follow
              if (!lit("\\u")) err("unpaired surrogate in \\u escape");
              const unsigned lo = hex4();
              if (lo < 0xDC00 || lo > 0xDFFF) err("unpaired surrogate in \\u escape");
              cp = 0x10000 + ((cp - 0xD800) << 10) + (lo - 0xDC00);
            } else if (cp >= 0xDC00 && cp <= 0xDFFF) {
              err("unpaired surrogate in \\u escape");
            }
            if (cp < 0x80) s += static_cast<char>(cp);
            else if (cp < 0x800) {
              s += static_cast<char>(0xC0 | (cp >> 6));
              s += static_cast<char>(0x80 | (cp & 0x3F));
            } else if (cp < 0x10000) {
              s += static_cast<char>(0xE0 | (cp >> 12));
              s += static_cast<char>(0x80 | ((cp >> 6) & 0x3F));
              s += static_cast<char>(0x80 | (cp & 0x3F));
            } else {
              s += static_cast<char>(0xF0 | (cp >> 18));
              s += static_cast<char>(0x80 | ((cp >> 12) & 0x3F));
              s += static_cast<char>(0x80 | ((cp >> 6) & 0x3F));
              s += static_cast<char>(0x80 | (cp & 0x3F));
            }
            break;
          }
          default: --p_; err(std::string("unknown escape '\\") + e + "'");
        }
      } else s += c;
    }
    if (p_ >= t_.size()) err("unterminated string");
    ++p_;
    return s;
  }
  Json value() {
    ws();
    if (p_ >= t_.size()) err("unexpected end");
    char c = t_[p_];
    if (c == '{') {
      ++p_;
      Json o = Json::object();
      ws();
      if (t_[p_] == '}') {
        ++p_;
        return o;
      }
      for (;;) {
        ws();
        std::string k = str();
        ws();
        if (t_[p_] != ':') err("expected ':'");
        ++p_;
        o[k] = value();
        ws();
        if (t_[p_] == ',') {
          ++p_;
          continue;
        }
        if (t_[p_] == '}') {
          ++p_;
          return o;
        }
        err("expected ',' or '}'");
      }
    }
    if (c == '[') {
      ++p_;
      Json a = Json::array();
      ws();
      if (t_[p_] == ']') {
        ++p_;
        return a;
      }
      for (;;) {
        a.push_back(value());
        ws();
        if (t_[p_] == ',') {
          ++p_;
          continue;
        }
        if (t_[p_] == ']') {
          ++p_;
          return a;
        }
        err("expected ',' or ']'");
      }
    }
    if (c == '"') return Json(str());
    if (lit("true")) return Json(true);
    if (lit("false")) return Json(false);
    if (lit("null")) return Json();
    // number: -?digits(.digits)?([eE][+-]?digits)?
    const size_t start = p_;
    auto is_digit = [&](size_t i) { return i < t_.size() && std::isdigit(static_cast<unsigned char>(t_[i])); };
    auto run = [&] {
      const size_t b = p_;
      while (is_digit(p_)) ++p_;
      return p_ > b;
    };
    if (p_ < t_.size() && t_[p_] == '-') ++p_;
    if (!is_digit(p_)) {
      p_ = start;
      err("unexpected character");
    }
    run();
    if (p_ < t_.size() && t_[p_] == '.') {
      ++p_;
      if (!run()) err("bad number (digits must follow '.')");
    }
    if (p_ < t_.size() && (t_[p_] == 'e' || t_[p_] == 'E')) {
      ++p_;
      if (p_ < t_.size() && (t_[p_] == '+' || t_[p_] == '-')) ++p_;
      if (!run()) err("bad number (digits must follow the exponent)");
    }
    double v = 0.0;
    auto [ptr, ec] = std::from_chars(t_.data() + start, t_.data() + p_, v);
    if (ec != std::errc() || ptr != t_.data() + p_) {
      p_ = start;
      err("bad number");
    }
    return Json(v);
  }
};
}  // namespace

Json Json::parse(const std::string& text) { return Parser(text).run(); }

Json read_json_file(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw InputError({path, 0, ""}, "cannot open JSON file");
  std::stringstream ss;
  ss << in.rdbuf();
  try {
    return Json::parse(ss.str());
  } catch (const std::invalid_argument& e) {
    throw InputError({path, 0, ""}, e.what());
  }
}

}  // namespace coral::io
