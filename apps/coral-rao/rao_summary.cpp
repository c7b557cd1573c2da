#include "rao_summary.hpp"

#include <cmath>

#include "coral/core/log.hpp"

namespace coral::app {

namespace {
io::Json finite_or_null(double v) { return std::isfinite(v) ? io::Json(v) : io::Json(); }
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
    m["period_s"] = finite_or_null(modes[i].period);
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
        r["std"] = finite_or_null(cr.stats.sigma);
        r["significant_amplitude"] = finite_or_null(cr.stats.significant_amplitude);
        r["tz_s"] = finite_or_null(cr.stats.tz);
        r["mpm_3h"] = finite_or_null(cr.stats.mpm);
      }
      resp.push_back(r);
    }
    o["responses"] = resp;
    ss.push_back(o);
  }
  j["sea_states"] = ss;
  io::Json notes = io::Json::array();
  for (const auto& n : model.notes) notes.push_back(n);
  j["notes"] = notes;
  j["warnings"] = static_cast<long>(log::warning_count());
  return j;
}

}  // namespace coral::app
