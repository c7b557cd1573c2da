#pragma once
/// Error types of CORAL. Every tool maps them to exit codes:
/// InputError/ConfigError -> 1, NumericalError -> 2, anything else -> 3.
#include <stdexcept>
#include <string>

namespace coral {

/// Base of all CORAL errors.
class Error : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// Where a value came from: file, 1-based line (0 if unknown) and key path.
struct SourceLocation {
  std::string file;
  int line = 0;
  std::string key;
  /// "file:line: key" with the missing parts left out.
  std::string str() const;
};

/// Bad user input (case file, data file, command line). Message format:
/// `spar.yaml:42: lines[3].segments[0].ea: must be > 0 (got -1.2e9 N)`.
class InputError : public Error {
 public:
  InputError(SourceLocation where, const std::string& message);
  const SourceLocation& where() const { return where_; }
  const std::string& message() const { return message_; }

 private:
  SourceLocation where_;
  std::string message_;
};

/// A consistent-looking input that cannot be run as configured
/// (e.g. a tool asked for an analysis the case does not define).
class ConfigError : public Error {
 public:
  using Error::Error;
};

/// Numerical trouble: NaN, divergence, failed factorisation. The message names
/// the body/line/DOF and the time or frequency where it happened.
class NumericalError : public Error {
 public:
  using Error::Error;
};

/// Exit codes shared by all tools.
enum class ExitCode : int { kOk = 0, kInput = 1, kNumerical = 2, kInternal = 3 };

}  // namespace coral
