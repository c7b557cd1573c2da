/// coral-rao: linear frequency-domain screening — RAOs, natural periods and spectral
/// responses (with stochastic drag linearisation) of every body of a case.
#include <iostream>

#include "common/tool.hpp"
#include "coral/core/error.hpp"
#include "rao_run.hpp"

int main(int argc, char** argv) {
  coral::app::ToolInfo info;
  info.name = "coral-rao";
  info.synopsis = "RAOs, natural periods and linear spectral responses";
  info.description =
      "Assembles the 6N x 6N frequency-domain equations of all bodies of CASE (WAMIT data, Morison\n"
      "members, hydrostatics with the weight term counted once, extra linear stiffness/damping),\n"
      "linearises drag and quadratic damping stochastically for every sea state (iterated to\n"
      "convergence), and writes to the output folder:\n"
      "  rao.csv              RAOs per sea_state (none = without drag), heading, frequency, body, DOF/point\n"
      "  natural_periods.csv  undamped natural periods with A(omega) iterated per mode\n"
      "  response.csv         spectral moments, std, significant value and 3-hour MPM per sea state\n"
      "  summary.json         all of the above plus linearisation histories and data diagnostics\n"
      "  rao_<body>*.png/svg, response_<sea state>_<body>.png/svg  plots\n"
      "Frequencies and headings: analysis.frequency (omega or periods, headings_deg).\n"
      "Mooring: analysis.frequency.mooring or --mooring; with lines, the bodies carrying line ends are\n"
      "solved in static equilibrium with their FE lines and the mooring stiffness there is added to K\n"
      "(summary.json `mooring`: mode, reason, per body the stiffness and its diagonal, the offset).";
  return coral::app::run_tool(
      argc, argv, info,
      [](boost::program_options::options_description& o) {
        o.add_options()("no-plots", "skip the figures (CSV and JSON only)")(
            "duration", boost::program_options::value<double>()->default_value(10800.0),
            "storm duration for the most probable maximum [s]")(
            "mooring", boost::program_options::value<std::string>()->default_value(""),
            "mooring stiffness: lines (FE lines linearised at the moored equilibrium) | matrix (linear_stiffness) | "
            "none | auto (default: analysis.frequency.mooring, itself auto: lines when lines end on bodies that have "
            "no linear_stiffness)")(
            "mooring-sea-state", boost::program_options::value<std::string>()->default_value(""),
            "with mooring from lines: the equilibrium carries this sea state's mean wind, current and drift loads "
            "(default: calm water)");
      },
      [](const coral::app::CommonOptions& common, const boost::program_options::variables_map& vm) {
        coral::app::RaoRunOptions opt;
        opt.plots = vm.count("no-plots") == 0;
        opt.duration = vm["duration"].as<double>();
        if (!(opt.duration > 0)) throw coral::InputError({"--duration", 0, ""}, "must be > 0 s");
        opt.mooring = vm["mooring"].as<std::string>();
        if (!opt.mooring.empty() && opt.mooring != "auto" && opt.mooring != "lines" && opt.mooring != "matrix" &&
            opt.mooring != "none")
          throw coral::InputError({"--mooring", 0, ""}, "'" + opt.mooring + "' is not one of: auto lines matrix none");
        opt.mooring_sea_state = vm["mooring-sea-state"].as<std::string>();
        coral::app::run_rao(common, opt);
      });
}
