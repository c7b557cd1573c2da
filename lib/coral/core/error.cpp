#include "coral/core/error.hpp"

namespace coral {

std::string SourceLocation::str() const {
  std::string s = file;
  if (line > 0) s += (s.empty() ? "line " : ":") + std::to_string(line);
  if (!key.empty()) s += (s.empty() ? "" : ": ") + key;
  return s;
}

static std::string compose(const SourceLocation& w, const std::string& m) {
  const std::string head = w.str();
  return head.empty() ? m : head + ": " + m;
}

InputError::InputError(SourceLocation where, const std::string& message)
    : Error(compose(where, message)), where_(std::move(where)), message_(message) {}

}  // namespace coral
