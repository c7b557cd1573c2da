/// coral-env: seeded wave and wind realisations of every sea state of a case, with their
/// realised (Welch) and target spectra and statistics.
#include "common/tool.hpp"
#include "coral/core/error.hpp"
#include "env_run.hpp"

int main(int argc, char** argv) {
  namespace po = boost::program_options;
  coral::app::ToolInfo info;
  info.name = "coral-env";
  info.synopsis = "wave and wind time series of every sea state, realised vs target spectra";
  info.description =
      "Realises the irregular sea (random phases, optional Rayleigh amplitudes, grid from\n"
      "analysis.time.wave_grid, seed analysis.time.seed) and the wind speed (API RP 2A or NPD spectrum,\n"
      "equal-area or uniform-period discretisation) of every sea state over analysis.time.duration\n"
      "at analysis.time.dt, and writes to the output folder:\n"
      "  waves.csv          time_s, eta_<sea state> [m] at the origin\n"
      "  wind.csv           time_s, wind_<sea state> [m/s] at the wind height\n"
      "  wave_spectra.csv   sea_state, omega_rad_s, target, realised, lower90, upper90 [m^2 s/rad]\n"
      "  wind_spectra.csv   the same for the wind speed [(m/s)^2 s/rad]\n"
      "  summary.json       target vs realised Hs, Tp, Tz, skewness, kurtosis (with standard errors),\n"
      "                     mean wind and turbulence intensity, grid, seed, band check\n"
      "  waves_<sea state>.png/svg, wind_<sea state>.png/svg  record excerpt and spectra\n"
      "The realised spectra are Welch estimates (Hann window, 50 % overlap); the 90 % band is the\n"
      "chi-square band of the estimate around the target.";
  return coral::app::run_tool(
      argc, argv, info,
      [](po::options_description& o) {
        o.add_options()("no-plots", "skip the figures (CSV and JSON only)")(
            "segment-length", po::value<size_t>()->default_value(0),
            "Welch segment length [samples], even; 0: largest power of two <= N/8")(
            "excerpt", po::value<double>()->default_value(600.0), "record length shown in the history plots [s]")(
            "wind-components", po::value<size_t>()->default_value(1000), "number of wind components N")(
            "wind-f-min", po::value<double>()->default_value(0.0), "lowest wind frequency [Hz]; 0: 1 / duration")(
            "wind-f-max", po::value<double>()->default_value(0.5), "wind cut-off frequency [Hz]")(
            "wind-height", po::value<double>()->default_value(0.0),
            "height of the wind record above MWL [m]; 0: the sea state's reference_height")(
            "wind-profile", po::value<std::string>()->default_value(""),
            "mean profile: power-law | npd-logarithmic; default: power law for api/constant, logarithmic for npd")(
            "wind-alpha", po::value<double>()->default_value(0.125), "power-law exponent [-]");
      },
      [](const coral::app::CommonOptions& common, const po::variables_map& vm) {
        coral::app::EnvRunOptions opt;
        opt.plots = vm.count("no-plots") == 0;
        opt.segment_length = vm["segment-length"].as<size_t>();
        opt.excerpt = vm["excerpt"].as<double>();
        opt.wind.components = vm["wind-components"].as<size_t>();
        opt.wind.f_min = vm["wind-f-min"].as<double>();
        opt.wind.f_max = vm["wind-f-max"].as<double>();
        opt.wind.height = vm["wind-height"].as<double>();
        opt.wind.profile = vm["wind-profile"].as<std::string>();
        opt.wind.power_law_exponent = vm["wind-alpha"].as<double>();
        if (opt.wind.components < 1) throw coral::InputError({"--wind-components", 0, ""}, "must be >= 1");
        if (!(opt.wind.f_max > 0)) throw coral::InputError({"--wind-f-max", 0, ""}, "must be > 0 Hz");
        if (opt.wind.f_min < 0) throw coral::InputError({"--wind-f-min", 0, ""}, "must be >= 0 Hz");
        if (opt.wind.height < 0) throw coral::InputError({"--wind-height", 0, ""}, "must be >= 0 m");
        if (!(opt.excerpt > 0)) throw coral::InputError({"--excerpt", 0, ""}, "must be > 0 s");
        if (opt.segment_length % 2 != 0 || (opt.segment_length > 0 && opt.segment_length < 8))
          throw coral::InputError({"--segment-length", 0, ""}, "must be even and >= 8 (or 0)");
        if (!opt.wind.profile.empty() && opt.wind.profile != "power-law" && opt.wind.profile != "npd-logarithmic")
          throw coral::InputError({"--wind-profile", 0, ""}, "must be power-law or npd-logarithmic");
        if (!(opt.wind.power_law_exponent >= 0 && opt.wind.power_law_exponent < 1))
          throw coral::InputError({"--wind-alpha", 0, ""}, "must be in [0, 1)");
        coral::app::run_env(common, opt);
      });
}
