#include "rao_run.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "coral/core/log.hpp"
#include "coral/core/text.hpp"
#include "coral/freq/natural_periods.hpp"
#include "coral/freq/response_solver.hpp"
#include "coral/freq/spectral_response.hpp"
#include "coral/io/csv.hpp"
#include "coral/io/json.hpp"
#include "coral/io/output_set.hpp"
#include "common/frequency_model.hpp"
#include "rao_mooring.hpp"
#include "rao_summary.hpp"
#include "rao_plots.hpp"

namespace coral::app {

namespace {

double phase_deg(Complex z) { return std::abs(z) > 0 ? std::arg(z) * kRadToDeg : 0.0; }

void write_rao_csv(io::OutputSet& out, const std::vector<RaoSet>& sets, const std::vector<double>& omega,
                   const std::vector<double>& headings_deg, const std::vector<freq::ResponseChannel>& channels) {
  io::CsvWriter w(out.open("rao.csv"), {"sea_state", "heading_deg", "omega_rad_s", "period_s", "body", "dof",
                                        "amplitude", "unit", "phase_deg"});
  for (const auto& s : sets)
    for (size_t h = 0; h < headings_deg.size(); ++h)
      for (size_t k = 0; k < omega.size(); ++k)
        for (const auto& c : channels) {
          const Complex v = c.value(s.x[h].col(static_cast<Eigen::Index>(k)), omega[k]);
          w.row({s.sea_state, headings_deg[h], omega[k], kTwoPi / omega[k], c.body, c.quantity, std::abs(v), c.rao_unit,
                 phase_deg(v)});
        }
}

void write_natural_periods(io::OutputSet& out, const std::vector<freq::NaturalMode>& modes,
                           const freq::FrequencySystem& sys) {
  io::CsvWriter w(out.open("natural_periods.csv"), {"mode", "period_s", "body", "dof"});
  for (size_t i = 0; i < modes.size(); ++i) {
    const auto& m = modes[i];
    io::CsvWriter::Cell period = std::isfinite(m.period) ? io::CsvWriter::Cell(m.period) : io::CsvWriter::Cell("inf");
    w.row({static_cast<long>(i + 1), period, sys.bodies()[static_cast<size_t>(m.body)].name, dof_name(m.dof)});
  }
}

void write_response_csv(io::OutputSet& out, const std::vector<SeaResult>& seas,
                        const std::vector<freq::ResponseChannel>& channels) {
  io::CsvWriter w(out.open("response.csv"),
                  {"sea_state", "body", "dof", "unit", "m0", "m1", "m2", "m4", "std", "significant_amplitude",
                   "significant_double_amplitude", "tz_s", "tp_s", "mpm_3h", "regular_amplitude"});
  const std::string empty;
  for (const auto& s : seas)
    for (size_t c = 0; c < channels.size(); ++c) {
      const auto& r = s.response[c];
      if (s.regular) {
        w.row({s.name, channels[c].body, channels[c].quantity, channels[c].unit, empty, empty, empty, empty, empty, empty,
               empty, empty, empty, empty, r.amplitude});
      } else {
        const auto& t = r.stats;
        w.row({s.name, channels[c].body, channels[c].quantity, channels[c].unit, t.m0, t.m1, t.m2, t.m4, t.sigma,
               t.significant_amplitude, t.significant_double_amplitude, t.tz, t.tp, t.mpm, empty});
      }
    }
}

}  // namespace

void run_rao(const CommonOptions& common, const RaoRunOptions& opt) {
  io::Case c = io::read_case(common.case_file, common.overrides);
  const RaoMooring mooring = apply_mooring(c, opt.mooring, opt.mooring_sea_state);
  for (const auto& s : c.unparsed_sections)
    log::info("note: section '" + s + "' is not used by coral-rao (mooring enters as linear_stiffness)");
  if (!c.frequency.defined)
    throw InputError({c.frequency.where.file, std::max(c.frequency.where.line, 1), "analysis.frequency"},
                     "coral-rao needs analysis.frequency (omega or periods, headings_deg)");
  // stage messages: shown on a terminal or with --progress (the run takes about a second)
  auto progress = [&](const std::string& m) {
    if (common.progress) log::info(m);
  };
  progress("coral-rao: building the model of " + c.name);
  FrequencyModel model = build_frequency_model(c);
  const freq::FrequencySystem& sys = *model.system;
  const auto range = sys.wamit_range();
  if (c.frequency.omega.front() < range.first * (1 - 1e-9) || c.frequency.omega.back() > range.second * (1 + 1e-9))
    log::warning("analysis.frequency reaches outside the WAMIT frequency range [" + format_number(range.first, 4) +
                 ", " + format_number(range.second, 4) + "] rad/s: the hydrodynamic data are held at their end values there");
  const auto channels = freq::make_channels(sys, model.points);
  std::vector<double> betas;
  for (double h : c.frequency.headings_deg) betas.push_back(h * kDegToRad);

  progress("natural periods and RAOs on " + std::to_string(c.frequency.omega.size()) + " frequencies x " +
           std::to_string(betas.size()) + " headings ...");
  const std::vector<freq::NaturalMode> modes = freq::natural_modes(sys);
  freq::ResponseSolver solver(sys, c.frequency.omega, betas);
  std::vector<RaoSet> sets(1);
  sets[0].sea_state = "none";
  solver.solve(nullptr, sets[0].x);

  std::vector<SeaResult> seas;
  const bool drag = sys.has_drag();
  for (const auto& ss : model.sea_states) try {
    SeaResult r;
    r.name = ss.name;
    r.regular = ss.input.regular;
    r.sea = &ss;
    if (drag) {
      progress("sea state " + ss.name + ": linearising drag ...");
      r.drag = freq::linearise_drag(sys, ss.input, c.frequency.drag_tolerance, c.frequency.drag_max_iterations);
      progress("  " + std::to_string(r.drag.iterations) + " iterations, last change " +
                format_number(r.drag.history.empty() ? 0.0 : r.drag.history.back(), 3) +
                (r.drag.converged ? " (converged)" : " (NOT converged)"));
      RaoSet s;
      s.sea_state = ss.name;
      solver.solve(&r.drag, s.x);
      sets.push_back(std::move(s));
    }
    r.response = freq::spectral_response(sys, ss.input, drag ? &r.drag : nullptr, channels, opt.duration);
    r.has_drag = drag;
    seas.push_back(std::move(r));
  } catch (const InputError& e) {
    throw InputError(ss.where, "sea state '" + ss.name + "': " + e.message());
  }

  io::OutputSet out(common.output_dir);
  write_rao_csv(out, sets, c.frequency.omega, c.frequency.headings_deg, channels);
  write_natural_periods(out, modes, sys);
  write_response_csv(out, seas, channels);
  io::Json summary = rao_summary(c, common, model, modes, seas, channels, opt.duration);
  summary["mooring"] = mooring.json;
  out.open("summary.json") << summary.dump(2);
  if (opt.plots) progress("writing plots ...");
  if (opt.plots) write_rao_plots(out, sets, seas, c.frequency.omega, c.frequency.headings_deg, channels, modes, sys);
  out.commit();
  log::info("coral-rao: results in " + common.output_dir.string() + " (" + std::to_string(out.names().size()) + " files)");
}

}  // namespace coral::app
