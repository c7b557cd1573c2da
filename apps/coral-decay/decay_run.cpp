#include "decay_run.hpp"

#include <algorithm>
#include <cmath>

#include "common/file_names.hpp"
#include "coral/core/error.hpp"
#include "coral/core/log.hpp"
#include "coral/core/text.hpp"
#include "coral/io/case_model.hpp"
#include "coral/io/json.hpp"
#include "coral/io/output_set.hpp"
#include "decay_outputs.hpp"
#include "decay_sim.hpp"

namespace coral::app {

namespace {

post::DecayOptions analysis_options(const io::DecayAnalysisSpec& s, const DecayRecord& r) {
  post::DecayOptions o;
  o.equilibrium = r.equilibrium;
  o.skip_cycles = static_cast<size_t>(s.skip_cycles);
  o.min_amplitude_ratio = s.min_amplitude_ratio;
  o.drift_correction = s.drift_correction;
  o.t0 = r.time.empty() ? 0.0 : r.time.front();
  return o;
}

DecayOutcome analyse(DecayRecord r, const io::DecayAnalysisSpec& spec) {
  DecayOutcome o;
  const double dt = (r.time.back() - r.time.front()) / static_cast<double>(r.time.size() - 1);
  o.result = post::analyse_decay(r.value, dt, analysis_options(spec, r));
  o.record = std::move(r);
  return o;
}

void log_outcome(const DecayOutcome& o) {
  const auto& r = o.result;
  std::string line = "  " + o.record.name + ": T = " + format_number(r.period, 5) + " s, zeta = " +
                     format_number(100.0 * r.damping_ratio, 4) + " % over " + std::to_string(r.cycles_used) + " cycles";
  if (std::isfinite(o.record.rao_period))
    line += " (coral-rao Tn " + format_number(o.record.rao_period, 5) + " s, decay Tn " +
            format_number(r.undamped_period, 5) + " s)";
  log::info(line);
}

}  // namespace

void run_decay(const CommonOptions& common, const DecayRunOptions& opt) {
  auto progress = [&](const std::string& m) {
    if (common.progress) log::info(m);
  };
  std::vector<DecayOutcome> outcomes;
  io::Json summary = io::Json::object();
  summary["tool"] = "coral-decay";
  summary["command"] = command_line(common);
  io::Json notes = io::Json::array();
  if (!opt.from_csv.empty()) {
    summary["source"] = "csv";
    summary["file"] = opt.from_csv.string();
    io::DecayAnalysisSpec spec;  // defaults
    for (auto& r : decay_io::read_records(opt)) outcomes.push_back(analyse(std::move(r), spec));
  } else {
    io::Case c = io::read_case(common.case_file, common.overrides);
    summary["source"] = "simulation";
    summary["case"] = c.name;
    summary["case_file"] = common.case_file.string();
    std::string note;
    const std::vector<double> rao = rao_natural_periods(c, note);
    if (!note.empty()) {
      log::warning(note);
      notes.push_back(note);
    }
    std::vector<io::DecayTestSpec> tests = decay_tests(c);
    if (!opt.only.empty()) {
      std::vector<io::DecayTestSpec> kept;
      for (const auto& name : opt.only) {
        auto it = std::find_if(tests.begin(), tests.end(), [&](const io::DecayTestSpec& t) { return t.name == name; });
        if (it == tests.end()) {
          std::vector<std::string> names;
          for (const auto& t : tests) names.push_back(t.name);
          const std::string hint = closest_match(name, names);
          throw InputError({"--test", 0, name}, "no decay test named '" + name + "'" +
                                                     (hint.empty() ? "" : " (did you mean '" + hint + "'?)"));
        }
        kept.push_back(*it);
      }
      tests = kept;
    }
    summary["sea_state"] = c.decay.sea_state.empty() ? std::string("calm") : c.decay.sea_state;
    summary["radiation"] = c.decay.radiation;
    summary["drag"] = c.decay.drag;
    summary["drift_correction"] = c.decay.drift_correction;
    progress("coral-decay: " + std::to_string(tests.size()) + " free-decay tests of " + c.name);
    for (const auto& t : tests) {
      const size_t k = 6 * static_cast<size_t>(c.body_index(t.body)) + static_cast<size_t>(t.dof);
      DecayRecord r = simulate_decay(c, t, rao[k], progress);
      outcomes.push_back(analyse(std::move(r), c.decay));
      log_outcome(outcomes.back());
    }
  }
  io::OutputSet out(common.output_dir);
  io::Json tests = io::Json::array();
  for (const auto& o : outcomes) {
    decay_io::write_series(out, o);
    decay_io::write_cycles(out, o);
    tests.push_back(decay_io::test_json(o));
  }
  decay_io::write_natural_periods(out, outcomes);
  summary["tests"] = tests;
  summary["notes"] = notes;
  if (opt.plots) {
    progress("writing plots ...");
    for (const auto& o : outcomes) decay_io::write_plots(out, o);
  }
  out.open("summary.json") << summary.dump(2);
  out.commit();
  log::info("coral-decay: results in " + common.output_dir.string() + " (" + std::to_string(out.names().size()) + " files)");
}

}  // namespace coral::app
