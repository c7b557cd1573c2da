#pragma once
/// Minimal logging to stderr with levels; tools set the level from -v/-q.
#include <string>

namespace coral::log {

enum class Level { kError = 0, kWarning = 1, kInfo = 2, kDebug = 3 };

void set_level(Level level);
Level level();
void error(const std::string& msg);
void warning(const std::string& msg);
void info(const std::string& msg);
void debug(const std::string& msg);
/// Number of warnings issued so far (tools report it in summary.json).
int warning_count();

}  // namespace coral::log
