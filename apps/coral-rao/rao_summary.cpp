#include "rao_summary.hpp"

#include <algorithm>
#include <cmath>

#include "coral/core/log.hpp"
#include "coral/core/text.hpp"
#include "coral/hydro/hydro_diagnostics.hpp"

namespace coral::app {

namespace {

std::string dof_label(size_t i) { return "body" + std::to_string(i / 6 + 1) + "." + dof_name(static_cast<int>(i % 6)); }

/// Data diagnostics of one WAMIT database: asymmetry of A and B, negative damping, spikes.
io::Json wamit_diagnostics(const hydro::HydroDatabase& db) {
  io::Json d = io::Json::object();
  d["source"] = db.source();
  io::Json asym = io::Json::array();
  auto entries = hydro::radiation_asymmetry(db);
  std::sort(entries.begin(), entries.end(), [](const auto& a, const auto& b) { return a.max_relative > b.max_relative; });
  for (const auto& e : entries) {
    if (e.max_relative < 1e-3) continue;
    io::Json o = io::Json::object();
    o["quantity"] = hydro::to_string(e.quantity);
    o["i"] = dof_label(e.i);
    o["j"] = dof_label(e.j);
    o["max_relative_asymmetry"] = e.max_relative;
    o["omega_rad_s"] = e.omega;
    o["value_ij"] = e.x_ij;
    o["value_ji"] = e.x_ji;
    asym.push_back(o);
  }
  d["asymmetry"] = asym;
  io::Json neg = io::Json::array();
  for (const auto& n : hydro::negative_damping(db)) {
    io::Json o = io::Json::object();
    o["dof"] = dof_label(n.dof);
    o["frequencies"] = static_cast<long>(n.omega.size());
    o["most_negative"] = n.most_negative;
    o["omega_most_negative_rad_s"] = n.omega_most_negative;
    neg.push_back(o);
    log::warning(db.source() + ": negative damping B(" + dof_label(n.dof) + ") at " + std::to_string(n.omega.size()) +
                 " frequencies (most negative " + format_number(n.most_negative, 4) + " at " +
                 format_number(n.omega_most_negative, 4) + " rad/s)");
  }
  d["negative_damping"] = neg;
  io::Json sp = io::Json::array();
  for (const auto& s : hydro::irregular_frequency_spikes(db)) {
    io::Json o = io::Json::object();
    o["quantity"] = hydro::to_string(s.quantity);
    o["dof"] = dof_label(s.dof);
    o["omega_rad_s"] = s.omega;
    o["value"] = s.value;
    o["neighbour_prediction"] = s.predicted;
    o["ratio"] = s.ratio;
    sp.push_back(o);
  }
  d["irregular_frequency_spikes"] = sp;
  if (sp.size() > 0) log::warning(db.source() + ": " + std::to_string(sp.size()) + " suspected irregular-frequency spikes (see summary.json)");
  return d;
}
}  // namespace

io::Json rao_summary(const io::Case& c, const CommonOptions& common, const FrequencyModel& model,
                     const std::vector<freq::NaturalMode>& modes, const std::vector<SeaResult>& seas,
                     const std::vector<freq::ResponseChannel>& channels, double duration) {
  const freq::FrequencySystem& sys = *model.system;
  io::Json j = io::Json::object();
  j["tool"] = "coral-rao";
  j["case"] = c.name;
  j["case_file"] = c.file.string();
  j["command"] = command_line(common);
  j["storm_duration_s"] = duration;
  io::Json bodies = io::Json::array();
  for (size_t b = 0; b < sys.nbody(); ++b) {
    const auto& body = sys.bodies()[b];
    io::Json o = io::Json::object();
    o["name"] = body.name;
    o["mass_kg"] = body.mass(0, 0);
    o["morison_strips"] = body.members ? static_cast<long>(body.members->strips().size()) : 0L;
    if (body.members) {
      o["member_displaced_volume_m3"] = body.members->hydrostatics().volume;
      o["member_waterplane_area_m2"] = body.members->hydrostatics().waterplane_area;
    }
    for (const auto& g : sys.groups())
      for (size_t k = 0; k < g.bodies.size(); ++k)
        if (g.bodies[k] == static_cast<int>(b)) {
          o["wamit"] = g.db->source();
          o["wamit_body_index"] = static_cast<long>(g.db_bodies[k] + 1);
        }
    io::Json k = io::Json::array();
    for (int i = 0; i < 6; ++i) {
      io::Json row = io::Json::array();
      for (int jj = 0; jj < 6; ++jj) row.push_back(sys.stiffness()(6 * static_cast<Eigen::Index>(b) + i, 6 * static_cast<Eigen::Index>(b) + jj));
      k.push_back(row);
    }
    o["restoring_matrix"] = k;
    bodies.push_back(o);
  }
  j["bodies"] = bodies;
  io::Json np = io::Json::array();
  for (size_t i = 0; i < modes.size(); ++i) {
    io::Json m = io::Json::object();
    m["mode"] = static_cast<long>(i + 1);
    m["period_s"] = io::Json(modes[i].period);
    m["body"] = sys.bodies()[static_cast<size_t>(modes[i].body)].name;
    m["dof"] = dof_name(modes[i].dof);
    m["energy_share"] = modes[i].energy_share;
    m["added_mass_iterations"] = static_cast<long>(modes[i].iterations);
    m["converged"] = modes[i].converged;
    np.push_back(m);
  }
  j["natural_periods"] = np;
  io::Json ss = io::Json::array();
  for (const auto& s : seas) {
    io::Json o = io::Json::object();
    o["name"] = s.name;
    o["waves"] = s.sea->spectrum->describe();
    o["hs_m"] = s.sea->spectrum->hs();
    o["tp_s"] = s.sea->spectrum->tp();
    o["spreading"] = s.sea->spreading;
    o["directions"] = static_cast<long>(s.sea->input.beta.size());
    o["energy_outside_hydro_range"] = s.sea->lost_energy_fraction;
    if (s.has_drag) {
      io::Json d = io::Json::object();
      d["iterations"] = static_cast<long>(s.drag.iterations);
      d["converged"] = s.drag.converged;
      d["relative_change_history"] = io::Json::numbers(s.drag.history);
      o["drag_linearisation"] = d;
    }
    io::Json resp = io::Json::array();
    for (size_t ch = 0; ch < channels.size(); ++ch) {
      io::Json r = io::Json::object();
      r["body"] = channels[ch].body;
      r["dof"] = channels[ch].quantity;
      r["unit"] = channels[ch].unit;
      const auto& cr = s.response[ch];
      if (s.regular) {
        r["amplitude"] = cr.amplitude;
      } else {
        r["std"] = io::Json(cr.stats.sigma);
        r["significant_amplitude"] = io::Json(cr.stats.significant_amplitude);
        r["tz_s"] = io::Json(cr.stats.tz);
        r["mpm_3h"] = io::Json(cr.stats.mpm);
      }
      resp.push_back(r);
    }
    o["responses"] = resp;
    ss.push_back(o);
  }
  j["sea_states"] = ss;
  io::Json diag = io::Json::array();
  for (const auto& g : sys.groups()) diag.push_back(wamit_diagnostics(*g.db));
  j["hydro_diagnostics"] = diag;
  io::Json notes = io::Json::array();
  for (const auto& n : model.notes) notes.push_back(n);
  j["notes"] = notes;
  j["warnings"] = static_cast<long>(log::warning_count());
  return j;
}

}  // namespace coral::app
