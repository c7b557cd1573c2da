#include "coral/core/log.hpp"

#include <atomic>
#include <cstdio>

namespace coral::log {
namespace {
std::atomic<int> g_level{static_cast<int>(Level::kInfo)};
std::atomic<int> g_warnings{0};
void emit(Level l, const char* tag, const std::string& m) {
  if (static_cast<int>(l) > g_level.load()) return;
  std::fprintf(stderr, "%s%s\n", tag, m.c_str());
}
}  // namespace

void set_level(Level l) { g_level = static_cast<int>(l); }
Level level() { return static_cast<Level>(g_level.load()); }
void error(const std::string& m) { emit(Level::kError, "error: ", m); }
void warning(const std::string& m) {
  ++g_warnings;
  emit(Level::kWarning, "warning: ", m);
}
void info(const std::string& m) { emit(Level::kInfo, "", m); }
void debug(const std::string& m) { emit(Level::kDebug, "debug: ", m); }
int warning_count() { return g_warnings.load(); }

}  // namespace coral::log
