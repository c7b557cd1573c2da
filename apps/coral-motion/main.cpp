/// coral-motion: dynamics of every line of a case with its end B (fairlead) driven by a
/// prescribed motion (harmonic or a time series), FE slender-rod lines, Newmark + Newton.
#include "common/tool.hpp"
#include "coral/core/error.hpp"
#include "motion_run.hpp"

int main(int argc, char** argv) {
  namespace po = boost::program_options;
  coral::app::ToolInfo info;
  info.name = "coral-motion";
  info.synopsis = "tension histories of lines with a prescribed fairlead (end_b) motion";
  info.description =
      "Starts every line of CASE from its static equilibrium and drives end_b with the given motion\n"
      "(displacement from its static position), end_a held. Newmark average acceleration (2nd order),\n"
      "Newton per step, Morison drag on the relative velocity, added mass, seabed contact/damping.\n"
      "Writes to the output folder:\n"
      "  tensions.csv   time_s, then per line <name>_top_N (end_b) and <name>_bottom_N (end_a)\n"
      "  summary.json   per line: static, min, max, mean, std, peak-to-peak of both end tensions [N]\n"
      "  tensions.png/.svg  top tension histories";
  return coral::app::run_tool(
      argc, argv, info,
      [](po::options_description& o) {
        o.add_options()("motion", po::value<std::string>()->default_value(""),
                        "harmonic:SURGE_AMP,HEAVE_AMP,PERIOD (m, m, s), ramped in over one period")(
            "motion-file", po::value<std::string>()->default_value(""),
            "time series: columns time x y z [s, m] (further columns ignored)")(
            "duration", po::value<double>()->default_value(-1.0), "simulated time [s] (default: file / 5 periods)")(
            "dt", po::value<double>()->default_value(0.02), "time step [s]")(
            "axial-damping", po::value<double>()->default_value(0.0),
            "internal axial damping ratio of an element's axial mode (MoorDyn -BA)")(
            "sea-state", po::value<std::string>()->default_value(""), "steady current of this sea state");
      },
      [](const coral::app::CommonOptions& common, const po::variables_map& vm) {
        coral::app::MotionRunOptions opt;
        std::string m = vm["motion"].as<std::string>();
        opt.motion_file = vm["motion-file"].as<std::string>();
        if (!m.empty()) {
          if (m.rfind("harmonic:", 0) != 0) throw coral::InputError({"--motion", 0, ""}, "expected harmonic:SURGE,HEAVE,PERIOD");
          opt.harmonic = m.substr(9);
        }
        if (opt.harmonic.empty() == opt.motion_file.empty())
          throw coral::InputError({"--motion", 0, ""}, "give exactly one of --motion harmonic:... and --motion-file");
        opt.duration = vm["duration"].as<double>();
        opt.dt = vm["dt"].as<double>();
        if (!(opt.dt > 0.0) || opt.dt > 10.0) throw coral::InputError({"--dt", 0, ""}, "must be in (0, 10] s");
        opt.axial_damping = vm["axial-damping"].as<double>();
        if (opt.axial_damping < 0.0) throw coral::InputError({"--axial-damping", 0, ""}, "must be >= 0");
        opt.sea_state = vm["sea-state"].as<std::string>();
        coral::app::run_motion(common, opt);
      });
}
