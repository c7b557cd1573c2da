/// coral-irf: radiation retardation functions K(t), A(inf) by Ogilvie, Kramers-Kronig check,
/// kernel lengths and optional state-space fits of every WAMIT database of a case.
#include <string>

#include "common/tool.hpp"
#include "coral/core/error.hpp"
#include "irf_run.hpp"

namespace po = boost::program_options;

int main(int argc, char** argv) {
  coral::app::ToolInfo info;
  info.name = "coral-irf";
  info.synopsis = "retardation functions, A(inf) and state-space radiation models";
  info.description =
      "For every WAMIT database of CASE computes K(t) = (2/pi) int B(w) cos(wt) dw for all 6N x 6N pairs\n"
      "(piecewise-linear B integrated exactly, B(0) = 0, optional power-law tail B ~ w^-p beyond the data),\n"
      "A(inf) from the Ogilvie relation (median over the check band) against the PER = 0 row, the\n"
      "Kramers-Kronig reconstruction of A(w), kernel lengths, and optionally a stable state-space fit\n"
      "per pair with a passivity check. Writes to the output folder:\n"
      "  irf.csv        time_s + one column K_<body>.<dof>_<body>.<dof> per non-negligible pair [SI]\n"
      "  a_inf.csv      A(inf) per pair: Ogilvie, PER = 0 row, mismatch, spread\n"
      "  summary.json   options, per pair: kernel length, tail, A(inf) mismatch, KK error, fit\n"
      "  state_space.ss state-space model, SS_Fitting/HydroDyn layout (with --state-space)\n"
      "  fit_quality.csv per pair: order, band, errors of K, B, A and K(t), poles, passivity (with --state-space)\n"
      "  irf_<body>, damping_<body>, added_mass_<body> .png/.svg plots\n"
      "CASE needs bodies[].hydrodynamics.wamit (rho and g from environment).";
  return coral::app::run_tool(
      argc, argv, info,
      [](po::options_description& o) {
        o.add_options()
          ("dt", po::value<std::string>()->default_value("auto"), "time step of K [s]; auto = pi/(20 w_max)")
          ("duration", po::value<std::string>()->default_value("auto"),
           "length of K [s]; auto = search up to pi/max(dw) and cut irf.csv at the kernel length")
          ("tail", po::value<std::string>()->default_value("fit"), "high-frequency tail of B: fit (power law) | none")
          ("tail-points", po::value<int>()->default_value(5), "data points of the tail fit")
          ("pairs", po::value<std::string>()->default_value("all"), "all | diagonal")
          ("negligible", po::value<double>()->default_value(1e-3),
           "pair negligible when max|B_ij| < this * sqrt(max|B_ii| max|B_jj|)")
          ("decay", po::value<double>()->default_value(1e-3), "kernel length: |K| stays below this fraction of max|K|")
          ("check-omega-max", po::value<std::string>()->default_value("auto"),
           "upper end of the A(inf)/KK check band [rad/s]; auto = below the first irregular-frequency spike; all")
          ("state-space", po::value<std::string>()->default_value("none"), "none | auto | ORDER (states per pair)")
          ("ss-max-order", po::value<int>()->default_value(10), "largest order tried by --state-space auto")
          ("ss-tolerance", po::value<double>()->default_value(0.01), "target relative fit error of --state-space auto")
          ("ss-omega-max", po::value<std::string>()->default_value("case"),
           "upper end of the state-space fit band [rad/s]: case (bodies[].hydrodynamics.wamit.state_space_omega_max, "
           "else auto) | auto (below irregular frequencies and negative damping) | a value")
          ("no-plots", "skip the figures");
      },
      [](const coral::app::CommonOptions& common, const po::variables_map& vm) {
        coral::app::IrfRunOptions opt;
        auto number_or = [&](const char* key, const char* word, double& out) {
          const std::string s = vm[key].as<std::string>();
          if (s == word) return;
          try {
            size_t used = 0;
            out = std::stod(s, &used);
            if (used != s.size() || !(out > 0)) throw std::invalid_argument(s);
          } catch (const std::exception&) {
            throw coral::InputError({std::string("--") + key, 0, ""}, std::string("must be '") + word + "' or a number > 0 (got '" + s + "')");
          }
        };
        number_or("dt", "auto", opt.retardation.dt);
        number_or("duration", "auto", opt.retardation.duration);
        const auto tail = coral::hydro::parse_tail_model(vm["tail"].as<std::string>());
        if (!tail) throw coral::InputError({"--tail", 0, ""}, "must be 'fit' or 'none'");
        opt.retardation.tail = *tail;
        const int tp = vm["tail-points"].as<int>();
        if (tp < 2) throw coral::InputError({"--tail-points", 0, ""}, "must be >= 2");
        opt.retardation.tail_points = static_cast<size_t>(tp);
        const auto pairs = coral::hydro::parse_pair_selection(vm["pairs"].as<std::string>());
        if (!pairs) throw coral::InputError({"--pairs", 0, ""}, "must be 'all' or 'diagonal'");
        opt.retardation.pairs = *pairs;
        opt.retardation.negligible = vm["negligible"].as<double>();
        opt.retardation.decay_fraction = vm["decay"].as<double>();
        if (!(opt.retardation.negligible >= 0 && opt.retardation.negligible < 1))
          throw coral::InputError({"--negligible", 0, ""}, "must be in [0, 1)");
        if (!(opt.retardation.decay_fraction > 0 && opt.retardation.decay_fraction < 1))
          throw coral::InputError({"--decay", 0, ""}, "must be in (0, 1)");
        const std::string cw = vm["check-omega-max"].as<std::string>();
        opt.auto_check_band = cw == "auto";
        if (cw != "auto" && cw != "all") number_or("check-omega-max", "all", opt.retardation.check_omega_max);
        const std::string ss = vm["state-space"].as<std::string>();
        if (ss == "auto") opt.ss_order = -1;
        else if (ss != "none") {
          double order = 0;
          number_or("state-space", "none", order);
          if (order < 2 || order > 40 || order != static_cast<int>(order))
            throw coral::InputError({"--state-space", 0, ""}, "must be none, auto or an integer order in [2, 40]");
          opt.ss_order = static_cast<int>(order);
        }
        opt.ss_max_order = vm["ss-max-order"].as<int>();
        if (opt.ss_max_order < 2 || opt.ss_max_order > 40) throw coral::InputError({"--ss-max-order", 0, ""}, "must be in [2, 40]");
        opt.ss_tolerance = vm["ss-tolerance"].as<double>();
        if (!(opt.ss_tolerance > 0)) throw coral::InputError({"--ss-tolerance", 0, ""}, "must be > 0");
        const std::string sw = vm["ss-omega-max"].as<std::string>();
        if (sw == "auto") opt.ss_omega_max = 0.0;
        else if (sw != "case") {
          number_or("ss-omega-max", "case", opt.ss_omega_max);
          if (opt.ss_omega_max < 1e-3 || opt.ss_omega_max > 1e3)
            throw coral::InputError({"--ss-omega-max", 0, ""}, "must be case, auto or a value in [0.001, 1000] rad/s");
        }
        opt.plots = vm.count("no-plots") == 0;
        coral::app::run_irf(common, opt);
      });
}
