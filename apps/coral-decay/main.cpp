/// coral-decay: free-decay tests per DOF (sim::Simulator), natural periods and damping per cycle,
/// damping versus amplitude; or the same analysis of recorded time series (--from-csv).
#include <cstring>
#include <string>
#include <vector>

#include "common/tool.hpp"
#include "coral/core/error.hpp"
#include "decay_run.hpp"

int main(int argc, char** argv) {
  namespace po = boost::program_options;
  coral::app::ToolInfo info;
  info.name = "coral-decay";
  info.synopsis = "free-decay tests: natural periods and damping per DOF";
  info.default_output = "decay";
  info.description =
      "Runs one free-decay simulation per test of analysis.decay (default: every DOF of every body,\n"
      "released from rest at 1 m / 1 deg from the static equilibrium, in calm water) with the coupled\n"
      "time-domain model of coral-sim, and analyses each record: zero crossings (cubic interpolation),\n"
      "peaks and troughs, period and log-decrement damping ratio zeta = delta / sqrt(4 pi^2 + delta^2)\n"
      "per cycle, the fit zeta(A) = zeta1 + zeta2 A (linear + quadratic damping: p1 = 2 wn zeta1,\n"
      "p2 = 3 pi zeta2 / 4). Writes to the output folder:\n"
      "  natural_periods.csv   body, dof, period_s (mean damped), damping_ratio (mean), cycles, and the\n"
      "                        coral-rao undamped period for comparison\n"
      "  decay_<test>.csv      time series: the DOF, the fitted envelope, the body's other DOFs\n"
      "  cycles_<test>.csv     per cycle: period, amplitude, log decrement, damping ratio\n"
      "  summary.json          all results, fit coefficients, run times, notes\n"
      "  decay_<test>.png/svg  decay trace with envelope; damping ratio versus amplitude\n"
      "With --from-csv FILE (no case needed) the columns of a recorded time series are analysed instead.";
  // --from-csv without a case: give run_tool the CSV as its positional argument.
  std::vector<char*> args(argv, argv + argc);
  bool from_csv = false, positional = false;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if (a == "--from-csv" || a.rfind("--from-csv=", 0) == 0) from_csv = true;
    if (a == "--from-csv" || a == "-o" || a == "--output" || a == "--set" || a == "--column" || a == "--time-column" ||
        a == "--test") {
      ++i;
      continue;
    }
    if (!a.empty() && a[0] != '-') positional = true;
  }
  std::string placeholder = "(from-csv)";
  if (from_csv && !positional) args.push_back(placeholder.data());
  return coral::app::run_tool(
      static_cast<int>(args.size()), args.data(), info,
      [](po::options_description& o) {
        o.add_options()("no-plots", "skip the figures (CSV and JSON only)")(
            "test", po::value<std::vector<std::string>>()->composing(),
            "run only this test (name as in analysis.decay.tests[].name, default <body>_<dof>); repeatable")(
            "from-csv", po::value<std::string>(), "analyse the columns of this time-series CSV instead of simulating")(
            "column", po::value<std::vector<std::string>>()->composing(),
            "with --from-csv: analyse this column (repeatable; default all but the time column)")(
            "time-column", po::value<std::string>()->default_value("time"),
            "with --from-csv: name of the time column [s] (time_s and t are also tried)");
      },
      [](const coral::app::CommonOptions& common, const po::variables_map& vm) {
        coral::app::DecayRunOptions opt;
        opt.plots = vm.count("no-plots") == 0;
        if (vm.count("test")) opt.only = vm["test"].as<std::vector<std::string>>();
        if (vm.count("from-csv")) opt.from_csv = vm["from-csv"].as<std::string>();
        if (vm.count("column")) opt.columns = vm["column"].as<std::vector<std::string>>();
        opt.time_column = vm["time-column"].as<std::string>();
        if (opt.from_csv.empty() && (vm.count("column") || !vm["time-column"].defaulted()))
          throw coral::InputError({"--column", 0, ""}, "--column and --time-column need --from-csv");
        coral::app::run_decay(common, opt);
      });
}
