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

io::Json body_json(MooredBody& b, const BodyEquilibrium& eq) {
  io::Json o = io::Json::object();
  o["name"] = b.name;
  o["offset_m"] = vec_json(eq.offset.head<3>());
  o["rotation_deg"] = vec_json(rotation_deg(b, eq.pose));   // roll, pitch, yaw from the rest orientation
  o["rotation_vector_rad"] = vec_json(eq.offset.tail<3>());
  o["position_m"] = vec_json(eq.pose.position);
  o["mass_kg"] = b.mass;
  o["displaced_volume_m3"] = b.displaced_volume;
  if (!b.note.empty()) o["note"] = b.note;
  io::Json bal = io::Json::object();
  bal["rest_weight_buoyancy"] = load_json(b.rest_load);
  bal["hydrostatic"] = load_json(eq.hydro_load);
  bal["lines"] = load_json(eq.mooring.load);
  bal["external"] = load_json(eq.external);
  bal["residual"] = load_json(eq.residual);
  o["load_balance"] = bal;
  o["newton_iterations"] = static_cast<double>(eq.iterations);
  // Consistent tangent against central finite differences (per 3x3 block, relative to its largest entry).
  const Mat6 fd = b.mooring.finite_difference_stiffness(eq.pose);
  const Mat6& k = eq.mooring.stiffness;
  double worst = 0.0;
  for (int bi = 0; bi < 2; ++bi)
    for (int bj = 0; bj < 2; ++bj) {
      const double scale = fd.block<3, 3>(3 * bi, 3 * bj).cwiseAbs().maxCoeff();
      if (scale <= 1e-9 * fd.cwiseAbs().maxCoeff()) continue;
      worst = std::max(worst, (k.block<3, 3>(3 * bi, 3 * bj) - fd.block<3, 3>(3 * bi, 3 * bj)).cwiseAbs().maxCoeff() / scale);
    }
  io::Json chk = io::Json::object();
  chk["max_relative_deviation"] = worst;
  chk["method"] = "central differences, 1 mm and 1e-5 rad";
  o["stiffness_check"] = chk;
  if (worst > 1e-3)
    log::warning("body '" + b.name + "': mooring stiffness differs from finite differences by " +
                 format_number(100 * worst, 3) + " %");
  io::Json diag = io::Json::array();
  for (int i = 0; i < 6; ++i) diag.push_back(k(i, i));
  o["mooring_stiffness_diagonal"] = diag;
  return o;
}

void write_stiffness_csv(std::ostream& os, const std::vector<MooredBody>& bodies,
                         const std::vector<BodyEquilibrium>& eqs) {
  std::vector<std::string> header{"dof"};
  for (const MooredBody& b : bodies)
    for (const char* d : kDof) header.push_back(b.name + "." + d);
  io::CsvWriter csv(os, header);
  const size_t n = bodies.size();
  for (size_t bi = 0; bi < n; ++bi)
    for (int i = 0; i < 6; ++i) {
      std::vector<io::CsvWriter::Cell> row{bodies[bi].name + "." + kDof[i]};
      for (size_t bj = 0; bj < n; ++bj)
        for (int j = 0; j < 6; ++j) row.push_back(bi == bj ? eqs[bi].mooring.stiffness(i, j) : 0.0);
      csv.row(row);
    }
}

}  // namespace coral::app
