/// coral-qtf: second-order wave forces — mean drift, slow-drift and sum-frequency force spectra
/// and a force record for the seeded realisation of analysis.time.
#include <string>

#include "common/tool.hpp"
#include "coral/core/error.hpp"
#include "qtf_model.hpp"

int main(int argc, char** argv) {
  coral::app::ToolInfo info;
  info.name = "coral-qtf";
  info.synopsis = "second-order wave forces from WAMIT QTFs or mean drift (Newman)";
  info.description =
      "Reads the second-order WAMIT files of every body of CASE (.12d/.12s full QTFs, or mean drift\n"
      ".7/.8/.9 through Newman's approximation; no other WAMIT file is needed) and writes:\n"
      "  drift.csv          mean-drift coefficients of every available method [N/m^2, N m/m^2]\n"
      "  force_spectra.csv  slow-drift S_F(mu) and sum-frequency spectra per sea state [N^2 s/rad]\n"
      "  qtf_force.csv      second-order force record of analysis.time (same seeded sea as coral-env/sim)\n"
      "  summary.json       per sea state and body DOF: mean_drift, slow_drift_std, sum_frequency_std,\n"
      "                     method and approximation notes (diagonal-heading for spread seas)\n"
      "  qtf_surge_*, drift_*, slow_drift_*, sum_frequency_*  .png/.svg plots\n"
      "Convention: F = Re sum_ij A_i A_j* Q-_ij e^{i(wi-wj)t} + Re sum_ij A_i A_j Q+_ij e^{i(wi+wj)t}\n"
      "(WAMIT's definition). On the record-length grid the record is built by inverse FFT.";
  return coral::app::run_tool(
      argc, argv, info,
      [](boost::program_options::options_description& o) {
        namespace po = boost::program_options;
        o.add_options()("no-plots", "skip the figures (CSV and JSON only)")(
            "no-time-series", "skip the force record (qtf_force.csv)")(
            "source", po::value<std::string>()->default_value("auto"),
            "difference-frequency source: auto (full .12d if present, else Newman), qtf, newman")(
            "drift-method", po::value<std::string>()->default_value("auto"),
            "mean-drift file for Newman: auto (.7, then .9, then .8), control_surface|7, momentum|8, pressure|9")(
            "newman-form", po::value<std::string>()->default_value("arithmetic"),
            "Newman off-diagonal: arithmetic (Qii+Qjj)/2 or geometric sgn*sqrt(|Qii Qjj|)")(
            "spectral-points", po::value<size_t>()->default_value(400),
            "uniform frequency points of the force-spectrum integrals (>= 16)");
      },
      [](const coral::app::CommonOptions& common, const boost::program_options::variables_map& vm) {
        coral::app::QtfRunOptions opt;
        opt.plots = vm.count("no-plots") == 0;
        opt.time_series = vm.count("no-time-series") == 0;
        opt.source = vm["source"].as<std::string>();
        if (opt.source != "auto" && opt.source != "qtf" && opt.source != "newman")
          throw coral::InputError({"--source", 0, ""}, "must be auto, qtf or newman (got '" + opt.source + "')");
        opt.drift_method = vm["drift-method"].as<std::string>();
        if (opt.drift_method != "auto") try {
            (void)coral::hydro::parse_drift_method(opt.drift_method);
          } catch (const std::exception& e) {
            throw coral::InputError({"--drift-method", 0, ""}, e.what());
          }
        try {
          opt.newman_form = coral::hydro::parse_newman_form(vm["newman-form"].as<std::string>());
        } catch (const std::invalid_argument& e) {
          throw coral::InputError({"--newman-form", 0, ""}, e.what());
        }
        opt.spectral_points = vm["spectral-points"].as<size_t>();
        if (opt.spectral_points < 16) throw coral::InputError({"--spectral-points", 0, ""}, "must be >= 16");
        coral::app::run_qtf(common, opt);
      });
}
