#pragma once
/// Shared pieces of the WAMIT numeric-file readers and writers (non-dimensional
/// records, WAMIT User Manual v7, ch. 4-5): the meaning of the first column,
/// the zero/infinite-frequency markers, strict tokenised reading of a file with
/// optional text header lines, and number formatting for the writers.
#include <Eigen/Dense>
#include <cstdio>
#include <initializer_list>
#include <string>
#include <string_view>
#include <vector>

namespace coral::io {

/// Boolean matrix/vector used for "this entry was listed in the file" masks.
using MaskX = Eigen::Array<bool, Eigen::Dynamic, Eigen::Dynamic>;
using MaskVecX = Eigen::Array<bool, Eigen::Dynamic, 1>;

/// What the first column (and the PER1/PER2 columns of QTF files) holds.
/// kPeriod: wave period PER [s] (WAMIT IPEROUT = 1, all shared files);
/// kFrequency: radian frequency omega [rad/s] (IPEROUT = 2).
/// Limits: in period mode PER = -1 is the infinite period (omega = 0) and
/// PER = 0 the zero period (omega = inf); in frequency mode, by the same rule
/// ("0" = zero of the variable, "-1" = infinite), omega = 0 is the zero
/// frequency and omega = -1 the infinite frequency.
enum class WamitFirstColumn { kPeriod, kFrequency };
std::string to_string(WamitFirstColumn c);
/// "period" | "frequency"; throws std::invalid_argument otherwise.
WamitFirstColumn parse_wamit_first_column(std::string_view text);

/// Reader options shared by all WAMIT readers.
struct WamitReadOptions {
  WamitFirstColumn first_column = WamitFirstColumn::kPeriod;
  /// Number of bodies N (DOF indices must be <= 6N); 0 = infer 6N from the
  /// largest index in the file (rounded up to a multiple of 6).
  size_t nbody = 0;
  /// Duplicate rows (same key) are accepted when every value agrees within
  /// this relative tolerance (the printed precision of WAMIT is 7 digits).
  double duplicate_rel_tol = 1e-6;
};

/// Writer options.
struct WamitWriteOptions {
  /// Significant digits of the values written (%.{digits-1}E); 17 makes the
  /// round trip exact in double precision. Range 2..17.
  int digits = 17;
  /// Text of the header line; empty = "CORAL WAMIT-format output -- <file>".
  /// Readers skip leading lines that do not start with a number.
  std::string header;
};

/// Classification of a first-column value.
enum class WamitPoint { kRegular, kZeroFrequency, kInfiniteFrequency };
struct WamitFrequency {
  WamitPoint point = WamitPoint::kRegular;
  double omega = 0.0;  ///< [rad/s] (0 and +inf for the limits)
};
/// Interprets a first-column value; throws std::invalid_argument for values that
/// are neither a positive period/frequency nor a limit marker.
WamitFrequency classify_first_column(double value, WamitFirstColumn c);
/// First-column value that encodes omega [rad/s] (regular point).
double first_column_value(double omega, WamitFirstColumn c);
/// First-column value that encodes a limit.
double first_column_value(WamitPoint limit, WamitFirstColumn c);

/// Number of rotational DOFs among 0-based indices (DOF % 6 >= 3 is rotational).
inline int rotation_count(size_t i) { return (i % 6 >= 3) ? 1 : 0; }
inline int rotation_count(size_t i, size_t j) { return rotation_count(i) + rotation_count(j); }

namespace detail {

/// A WAMIT numeric file read into memory: leading text header lines, then data
/// rows split on whitespace. Every accessor that fails throws InputError with
/// the file name, the 1-based line number and the column name.
class WamitTable {
 public:
  /// Reads `path`; throws InputError when it cannot be opened or has no data rows.
  explicit WamitTable(const std::string& path);
  const std::string& file() const { return file_; }
  const std::vector<std::string>& header() const { return header_; }
  size_t rows() const { return rows_.size(); }
  int line(size_t r) const { return rows_[r].line; }
  size_t columns(size_t r) const { return rows_[r].tokens.size(); }
  /// Throws unless row r has one of the allowed column counts; `layout` names the columns.
  void expect_columns(size_t r, std::initializer_list<size_t> allowed, const std::string& layout) const;
  /// Strict finite number in column c (0-based); `name` is the column name.
  double number(size_t r, size_t c, const char* name) const;
  /// Strict integer in column c.
  long integer(size_t r, size_t c, const char* name) const;
  /// Throws InputError at row r (line 0 if r == npos).
  [[noreturn]] void fail(size_t r, const std::string& key, const std::string& message) const;
  /// Throws InputError at an explicit line number.
  [[noreturn]] void fail_line(int line, const std::string& key, const std::string& message) const;

 private:
  struct Row {
    int line = 0;
    std::vector<std::string> tokens;
  };
  std::string file_;
  std::vector<std::string> header_;
  std::vector<Row> rows_;
};

/// Checks a DOF index (1-based in the file) against 6N; returns the 0-based index.
size_t checked_dof(const WamitTable& t, size_t r, size_t c, const char* name, size_t ndof_limit,
                   bool allow_negative = false);
/// 6N from the options or from the largest index seen.
size_t resolve_ndof(const WamitReadOptions& o, size_t max_index);
/// True when a and b agree within the duplicate tolerance.
bool agree(double a, double b, double rel_tol);
/// "%.{digits-1}E" with a leading space, digits clamped to 2..17.
std::string fmt(double v, int digits);
/// The first-column value as text with a label, for messages ("period 3.14 s").
std::string describe_first_column(double value, WamitFirstColumn c);
/// Header line to write.
std::string header_line(const WamitWriteOptions& w, const std::string& path);
/// Opens `path` for writing, throwing coral::Error on failure; writes to path + ".tmp"
/// and renames on commit() so a failed write never leaves a complete-looking file.
class AtomicFile {
 public:
  explicit AtomicFile(const std::string& path);
  ~AtomicFile();
  std::FILE* get() { return f_; }
  void commit();

 private:
  std::string path_, tmp_;
  std::FILE* f_ = nullptr;
};

}  // namespace detail
}  // namespace coral::io
