#include "common/tool.hpp"

#include <cstdio>
#include <iostream>
#include <unistd.h>

#include "coral/core/error.hpp"
#include "coral/core/log.hpp"

namespace po = boost::program_options;

namespace coral::app {

std::string command_line(const CommonOptions& o) {
  std::string s;
  for (const auto& a : o.argv) {
    if (!s.empty()) s += ' ';
    s += a.find(' ') == std::string::npos ? a : "'" + a + "'";
  }
  return s;
}

int run_tool(int argc, char** argv, const ToolInfo& info, const std::function<void(po::options_description&)>& extra,
             const std::function<void(const CommonOptions&, const po::variables_map&)>& body) {
  CommonOptions common;
  for (int i = 0; i < argc; ++i) common.argv.emplace_back(argv[i]);
  po::options_description opts("Options");
  opts.add_options()("help,h", "show this help and exit")(
      "output,o", po::value<std::string>()->default_value(info.default_output), "output folder (created if needed)")(
      "set", po::value<std::vector<std::string>>()->composing(),
      "override a case value: --set key.path=value (e.g. --set bodies[0].mass=\"4.2e7 kg\"); repeatable")(
      "progress", "show progress on stderr even when it is not a terminal")("verbose,v", "more messages")(
      "quiet,q", "only errors");
  if (extra) extra(opts);
  po::options_description hidden;
  hidden.add_options()("case", po::value<std::string>(), "case file");
  po::positional_options_description pos;
  pos.add("case", 1);
  po::options_description all;
  all.add(opts).add(hidden);
  try {
    po::variables_map vm;
    po::store(po::command_line_parser(argc, argv).options(all).positional(pos).run(), vm);
    po::notify(vm);
    if (vm.count("help")) {
      std::cout << info.name << " — " << info.synopsis << "\n\nUsage: " << info.name << " CASE.yaml [options]\n\n"
                << info.description << "\n\n"
                << opts << "\nExit codes: 0 ok, 1 bad input or usage, 2 numerical failure, 3 internal error.\n";
      return 0;
    }
    if (vm.count("quiet")) log::set_level(log::Level::kError);
    if (vm.count("verbose")) log::set_level(log::Level::kDebug);
    if (!vm.count("case")) {
      std::cerr << info.name << ": missing case file (see --help)\n";
      return static_cast<int>(ExitCode::kInput);
    }
    common.case_file = vm["case"].as<std::string>();
    common.output_dir = vm["output"].as<std::string>();
    if (vm.count("set")) common.overrides = vm["set"].as<std::vector<std::string>>();
    common.progress = vm.count("progress") > 0 || ::isatty(STDERR_FILENO);
    body(common, vm);
    return 0;
  } catch (const po::error& e) {
    std::cerr << info.name << ": " << e.what() << " (see --help)\n";
    return static_cast<int>(ExitCode::kInput);
  } catch (const InputError& e) {
    std::cerr << info.name << ": error: " << e.what() << "\n";
    return static_cast<int>(ExitCode::kInput);
  } catch (const ConfigError& e) {
    std::cerr << info.name << ": error: " << e.what() << "\n";
    return static_cast<int>(ExitCode::kInput);
  } catch (const NumericalError& e) {
    std::cerr << info.name << ": numerical failure: " << e.what() << "\n";
    return static_cast<int>(ExitCode::kNumerical);
  } catch (const std::exception& e) {
    std::cerr << info.name << ": internal error: " << e.what() << "\n";
    return static_cast<int>(ExitCode::kInternal);
  }
}

}  // namespace coral::app
