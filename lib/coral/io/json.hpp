#pragma once
/// A small JSON value (objects keep insertion order) with a writer and a
/// strict parser, for summary.json files and the tools/tests that read them.
#include <map>
#include <memory>
#include <string>
#include <utility>
#include <variant>
#include <vector>

namespace coral::io {

class Json {
 public:
  using Array = std::vector<Json>;
  using Object = std::vector<std::pair<std::string, Json>>;

  Json() = default;  // null
  Json(std::nullptr_t) {}
  Json(bool b) : v_(b) {}
  Json(double d) : v_(d) {}
  Json(int i) : v_(static_cast<double>(i)) {}
  Json(long i) : v_(static_cast<double>(i)) {}
  Json(size_t i) : v_(static_cast<double>(i)) {}
  Json(const char* s) : v_(std::string(s)) {}
  Json(std::string s) : v_(std::move(s)) {}
  Json(Array a) : v_(std::move(a)) {}
  static Json object() { Json j; j.v_ = Object{}; return j; }
  static Json array() { Json j; j.v_ = Array{}; return j; }
  /// Array of numbers.
  static Json numbers(const std::vector<double>& v);

  bool is_null() const { return std::holds_alternative<std::monostate>(v_); }
  bool is_object() const { return std::holds_alternative<Object>(v_); }
  bool is_array() const { return std::holds_alternative<Array>(v_); }
  bool is_number() const { return std::holds_alternative<double>(v_); }
  bool is_string() const { return std::holds_alternative<std::string>(v_); }
  bool is_bool() const { return std::holds_alternative<bool>(v_); }

  /// Object member access; inserts null when absent (object only).
  Json& operator[](const std::string& key);
  /// Object member lookup; throws std::out_of_range naming the key.
  const Json& at(const std::string& key) const;
  bool contains(const std::string& key) const;
  const Json& at(size_t i) const { return std::get<Array>(v_).at(i); }
  void push_back(Json j) { std::get<Array>(v_).push_back(std::move(j)); }
  size_t size() const;

  double number() const { return std::get<double>(v_); }
  bool boolean() const { return std::get<bool>(v_); }
  const std::string& string() const { return std::get<std::string>(v_); }
  const Array& array_items() const { return std::get<Array>(v_); }
  const Object& object_items() const { return std::get<Object>(v_); }

  /// Serialises with the given indent (0 = compact). Non-finite numbers become null.
  std::string dump(int indent = 2) const;
  /// Parses JSON text; throws std::invalid_argument with the offset on error.
  static Json parse(const std::string& text);

 private:
  std::variant<std::monostate, bool, double, std::string, Array, Object> v_;
  void dump_to(std::string& out, int indent, int depth) const;
};

/// Reads and parses a JSON file (InputError with the file name on failure).
Json read_json_file(const std::string& path);

}  // namespace coral::io
