#include "body_output.hpp"

#include <algorithm>
#include <cmath>

#include "coral/core/log.hpp"
#include "coral/core/text.hpp"
#include "coral/io/csv.hpp"

namespace coral::app {

namespace {

io::Json vec_json(const Vec3& v, double scale = 1.0) {
  io::Json a = io::Json::array();
  for (int k = 0; k < 3; ++k) a.push_back(v[k] * scale);
  return a;
}

io::Json load_json(const Vec6& l) {
  io::Json o = io::Json::object();
  o["force_N"] = vec_json(l.head<3>());
  o["moment_Nm"] = vec_json(l.tail<3>());
  return o;
}

const char* kDof[6] = {"surge", "sway", "heave", "roll", "pitch", "yaw"};

}  // namespace

LineCapacity line_capacity(const io::LineSpec& spec, const lines::LineModel& m, const lines::StaticSolution& s) {
  LineCapacity c;
  c.max_tension = std::max(s.end_a.tension, s.end_b.tension);
  for (const lines::LineSample& p : lines::sample_line(m, s.y, 4)) c.max_tension = std::max(c.max_tension, p.tension);
  for (const lines::LineElement& e : m.elements()) {
    const double v = m.types[static_cast<size_t>(e.type)].mbl;
    if (v > 0.0) c.mbl = c.mbl > 0.0 ? std::min(c.mbl, v) : v;
  }
  if (c.mbl > 0.0 && c.max_tension > 0.0) c.safety_factor = c.mbl / c.max_tension;
  if (spec.end_a.kind == io::LineEndSpec::Kind::kAnchor) {
    c.has_anchor = true;
    c.anchor_uplift = std::max(0.0, s.end_a.vertical);
  }
  if (spec.end_b.kind == io::LineEndSpec::Kind::kAnchor) {
    c.has_anchor = true;
    c.anchor_uplift = std::max(c.anchor_uplift, std::max(0.0, s.end_b.vertical));
  }
  return c;
}

double stiffness_check(MooredModel& m, const lines::Equilibrium& eq) {
  const MatX fd = m.network->finite_difference_stiffness(eq.poses);
  const MatX& k = eq.mooring.stiffness;
  double worst = 0.0;
  const Eigen::Index nb = fd.rows() / 3;
  for (Eigen::Index bi = 0; bi < nb; ++bi)
    for (Eigen::Index bj = 0; bj < nb; ++bj) {
      const double scale = fd.block<3, 3>(3 * bi, 3 * bj).cwiseAbs().maxCoeff();
      if (scale <= 1e-9 * fd.cwiseAbs().maxCoeff()) continue;
      worst = std::max(worst, (k.block<3, 3>(3 * bi, 3 * bj) - fd.block<3, 3>(3 * bi, 3 * bj)).cwiseAbs().maxCoeff() / scale);
    }
  if (worst > 1e-3)
    log::warning("mooring stiffness differs from finite differences by " + format_number(100 * worst, 3) + " %");
  return worst;
}

io::Json body_json(const MooredModel& m, size_t k, const lines::Equilibrium& eq, const VecX& force) {
  const auto o6 = static_cast<Eigen::Index>(6 * k);
  const lines::MooredBodyModel& b = m.models[k];
  io::Json o = io::Json::object();
  o["name"] = b.name;
  const Vec6 off = eq.offset.segment<6>(o6);
  o["offset_m"] = vec_json(off.head<3>());
  o["rotation_deg"] = vec_json(rotation_deg(b.rest, eq.poses[k]));   // roll, pitch, yaw from the rest orientation
  o["rotation_vector_rad"] = vec_json(off.tail<3>());
  o["position_m"] = vec_json(eq.poses[k].position);
  o["mass_kg"] = m.mass[k];
  o["displaced_volume_m3"] = m.displaced_volume[k];
  if (!m.notes[k].empty()) o["note"] = m.notes[k];
  const MeanLoads& ml = m.mean_loads[k];
  io::Json env = io::Json::object();
  env["wind"] = load_json(ml.wind);
  env["current_on_members"] = load_json(ml.current);
  env["wave_drift"] = load_json(ml.drift);
  env["wave_drift_source"] = ml.drift_source.empty() ? io::Json() : io::Json(ml.drift_source);
  env["total"] = load_json(ml.total());
  o["mean_environmental_loads"] = env;
  io::Json bal = io::Json::object();
  bal["rest_weight_buoyancy"] = load_json(b.rest_load);
  bal["hydrostatic"] = load_json(eq.hydro_load.segment<6>(o6));
  bal["lines"] = load_json(eq.mooring.load.segment<6>(o6));
  bal["environment"] = load_json(ml.total());
  bal["applied_force"] = load_json(force.segment<6>(o6));
  bal["external"] = load_json(eq.external.segment<6>(o6));
  bal["residual"] = load_json(eq.residual.segment<6>(o6));
  o["load_balance"] = bal;
  o["newton_iterations"] = static_cast<double>(eq.iterations);
  o["load_stages"] = static_cast<double>(eq.load_stages);
  io::Json diag = io::Json::array();
  for (Eigen::Index i = 0; i < 6; ++i) diag.push_back(eq.mooring.stiffness(o6 + i, o6 + i));
  o["mooring_stiffness_diagonal"] = diag;
  return o;
}

void write_stiffness_csv(std::ostream& os, const MooredModel& m, const lines::Equilibrium& eq,
                         const std::vector<std::string>& names) {
  std::vector<std::string> header{"dof"};
  for (const std::string& n : names)
    for (const char* d : kDof) header.push_back(n + "." + d);
  io::CsvWriter csv(os, header);
  const auto n = static_cast<Eigen::Index>(6 * m.bodies.size());
  for (Eigen::Index i = 0; i < n; ++i) {
    std::vector<io::CsvWriter::Cell> row{names[static_cast<size_t>(i / 6)] + "." + kDof[i % 6]};
    for (Eigen::Index j = 0; j < n; ++j) row.push_back(eq.mooring.stiffness(i, j));
    csv.row(row);
  }
}

}  // namespace coral::app
