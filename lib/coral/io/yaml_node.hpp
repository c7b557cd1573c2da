#pragma once
/// YAML case reading with source locations. A `CaseNode` wraps a yaml-cpp node
/// together with the file it came from and its key path (`bodies[0].mass`), so
/// every error names file, line and key. Values may carry units (see core/units.hpp).
#include <yaml-cpp/yaml.h>

#include <filesystem>
#include <initializer_list>
#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "coral/core/error.hpp"
#include "coral/core/types.hpp"
#include "coral/core/units.hpp"

namespace coral::io {

/// The document a node belongs to.
struct CaseDocument {
  std::filesystem::path file;  ///< path of the case file as given
  std::string display_name;    ///< what messages call it (file name)
  YAML::Node root;
  std::vector<std::string> overridden_paths;  ///< key paths set with --set (normalised)
};

class CaseNode {
 public:
  CaseNode(std::shared_ptr<const CaseDocument> doc, YAML::Node node, std::string path, int parent_line = 0);

  /// Loads a case file; throws InputError on YAML syntax errors (with line).
  static CaseNode load_file(const std::filesystem::path& file);
  /// Parses YAML text (for tests); `name` is used in messages.
  static CaseNode load_string(const std::string& text, const std::string& name = "<string>");

  // --- structure
  bool defined() const { return node_.IsDefined() && !node_.IsNull(); }
  bool is_map() const { return node_.IsMap(); }
  bool is_sequence() const { return node_.IsSequence(); }
  bool is_scalar() const { return node_.IsScalar(); }
  bool has(std::string_view key) const;
  /// Child of a map (undefined node when absent; its location is this node's line).
  CaseNode operator[](std::string_view key) const;
  /// Child that must exist.
  CaseNode required(std::string_view key) const;
  /// Element of a sequence.
  CaseNode at(size_t i) const;
  size_t size() const;
  /// Elements of a sequence (empty when undefined); error when not a sequence.
  std::vector<CaseNode> items() const;
  /// Keys of a map in document order.
  std::vector<std::string> keys() const;
  /// Rejects keys not in `allowed`, suggesting the closest one.
  void allow_keys(std::initializer_list<std::string_view> allowed) const;
  void allow_keys(const std::vector<std::string>& allowed) const;

  // --- location
  SourceLocation where() const;
  const std::string& path() const { return path_; }
  int line() const;
  [[noreturn]] void fail(const std::string& message) const;
  /// Logs a warning with this node's location.
  void warn(const std::string& message) const;

  // --- scalars
  std::string str() const;
  bool boolean() const;
  long integer() const;
  /// Plain number (no unit allowed).
  double number() const;
  /// Quantity of the given dimension in SI; plain numbers are SI times plain_scale.
  double quantity(const Dimension& d, double plain_scale = 1.0) const;
  /// Angle from a `_deg` key: returns degrees (plain numbers are degrees; "0.1 rad" converts).
  double degrees() const;
  /// Path value resolved against the case file's folder.
  std::filesystem::path file_path() const;

  // --- with defaults (key of this map)
  double quantity_or(std::string_view key, const Dimension& d, double def) const;
  double number_or(std::string_view key, double def) const;
  long integer_or(std::string_view key, long def) const;
  bool boolean_or(std::string_view key, bool def) const;
  std::string str_or(std::string_view key, const std::string& def) const;

  // --- vectors and matrices
  std::vector<double> quantities(const Dimension& d, size_t expected_size = 0) const;
  Vec3 vec3(const Dimension& d) const;
  /// rows x cols matrix given as a list of rows; each value a quantity of dimension d.
  MatX matrix(size_t rows, size_t cols, const Dimension& d) const;

  // --- checks (throw InputError with this location)
  double positive(double v, const std::string& unit = "") const;
  double non_negative(double v, const std::string& unit = "") const;
  double in_range(double v, double lo, double hi, const std::string& unit = "") const;

  const YAML::Node& yaml() const { return node_; }
  const CaseDocument& document() const { return *doc_; }

 private:
  std::shared_ptr<const CaseDocument> doc_;
  YAML::Node node_;
  std::string path_;
  int parent_line_ = 0;
};

/// Applies a `--set a.b[2].c=value` override to a document root. The value is
/// read as YAML (so `--set x=[1,2]` gives a list). Throws InputError naming the
/// override when the path cannot be followed. Returns the normalised key path.
std::string apply_override(YAML::Node root, const std::string& assignment);

/// Loads a case file and applies overrides in order.
CaseNode load_case(const std::filesystem::path& file, const std::vector<std::string>& overrides);

}  // namespace coral::io
