#pragma once
/// What every coral-* tool shares: the common options (case file, -o DIR,
/// --set key.path=value, -v/-q, --progress) and the mapping of errors to exit
/// codes (0 ok, 1 bad input or usage, 2 numerical failure, 3 internal error).
#include <boost/program_options.hpp>

#include <filesystem>
#include <functional>
#include <string>
#include <vector>

namespace coral::app {

/// Options every tool accepts.
struct CommonOptions {
  std::filesystem::path case_file;
  std::filesystem::path output_dir;
  std::vector<std::string> overrides;  ///< --set assignments in order
  bool progress = false;
  std::vector<std::string> argv;        ///< the command line as given (recorded in summaries)
};

/// Describes a tool for --help.
struct ToolInfo {
  std::string name;         ///< e.g. "coral-rao"
  std::string synopsis;     ///< one line
  std::string description;  ///< paragraph(s) shown by --help
  std::string default_output = "out";
};

/// Parses the command line, runs `body` and maps exceptions to exit codes.
/// `extra` adds tool-specific options; `body` gets the common options and the
/// parsed variables map. Returns the process exit code.
int run_tool(int argc, char** argv, const ToolInfo& info,
             const std::function<void(boost::program_options::options_description&)>& extra,
             const std::function<void(const CommonOptions&, const boost::program_options::variables_map&)>& body);

/// The command line joined with spaces (for summaries).
std::string command_line(const CommonOptions& o);

}  // namespace coral::app
