#pragma once
/// Names of output files derived from case names (bodies, sea states, lines).
#include <cctype>
#include <string>

namespace coral::app {

/// `s` with every character other than letters, digits, '-' and '_' replaced by '_'.
inline std::string file_safe(const std::string& s) {
  std::string o;
  for (char ch : s) o += (std::isalnum(static_cast<unsigned char>(ch)) || ch == '-' || ch == '_') ? ch : '_';
  return o;
}

}  // namespace coral::app
