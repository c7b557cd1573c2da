#include "rao_mooring.hpp"

#include "common/frequency_model.hpp"
#include "common/line_model_build.hpp"
#include "coral/core/log.hpp"
#include "coral/core/rotation.hpp"
#include "coral/core/text.hpp"

namespace coral::app {

namespace {

io::Json vec_json(const Eigen::Ref<const VecX>& v) {
  io::Json a = io::Json::array();
  for (Eigen::Index k = 0; k < v.size(); ++k) a.push_back(v[k]);
  return a;
}

Mat6 block_rotation(const Mat3& r) {
  Mat6 t = Mat6::Zero();
  t.topLeftCorner<3, 3>() = r;
  t.bottomRightCorner<3, 3>() = r;
  return t;
}

}  // namespace

RaoMooring apply_mooring(io::Case& c, const std::string& cli_mode, const std::string& sea_state) {
  RaoMooring r;
  r.mode = cli_mode.empty() ? c.frequency.mooring : cli_mode;
  r.reason = cli_mode.empty() ? (c.frequency.mooring == "auto" ? "" : "analysis.frequency.mooring") : "--mooring";
  r.sea_state = sea_state;
  std::vector<bool> moored(c.bodies.size(), false);
  bool has_lines = false;
  for (const io::LineSpec& l : c.lines)
    for (const io::LineEndSpec* e : {&l.end_a, &l.end_b})
      if (e->kind == io::LineEndSpec::Kind::kBody) {
        moored[static_cast<size_t>(c.body_index(e->body))] = true;
        has_lines = true;
      }
  bool moored_with_matrix = false;
  for (size_t k = 0; k < c.bodies.size(); ++k)
    moored_with_matrix = moored_with_matrix || (moored[k] && c.bodies[k].linear_stiffness != Mat6::Zero());
  if (r.mode == "auto") {
    r.mode = has_lines && !moored_with_matrix ? "lines" : "matrix";
    r.reason = !has_lines ? "auto: no line ends on a body"
               : moored_with_matrix ? "auto: a body carrying lines has a linear_stiffness (taken as its mooring)"
                                    : "auto: lines end on bodies and none of them has a linear_stiffness";
  }
  io::Json j = io::Json::object();
  j["mode"] = r.mode;
  j["reason"] = r.reason;
  if (r.mode == "matrix" && has_lines) log::info("coral-rao: mooring from linear_stiffness; the lines are not used");
  if (r.mode == "none") {
    for (io::BodySpec& b : c.bodies) b.linear_stiffness.setZero();
    if (has_lines) log::info("coral-rao: mooring none: the lines are not used and linear_stiffness is dropped");
  }
  if (r.mode == "lines") {
    if (!has_lines)
      throw InputError({c.frequency.where.file, std::max(c.frequency.where.line, 1), "analysis.frequency.mooring"},
                       "mooring from lines, but no line of the case ends on a body");
    for (size_t k = 0; k < c.bodies.size(); ++k)
      if (moored[k] && c.bodies[k].linear_stiffness != Mat6::Zero())
        log::warning("body '" + c.bodies[k].name + "': linear_stiffness is added to the stiffness of its lines; "
                     "if it is an equivalent of the same mooring it counts twice (use mooring: matrix)");
    const FrequencyModel fm = build_frequency_model(c);
    MooredModel mm = build_moored_model(c, fm, sea_state, "");
    const lines::Equilibrium eq = lines::solve_moored_equilibrium(mm.models, *mm.network, mm.environmental_load());
    const MatX& K = eq.mooring.stiffness;
    io::Json jb = io::Json::array();
    for (size_t a = 0; a < mm.bodies.size(); ++a) {
      for (size_t b = 0; b < mm.bodies.size(); ++b)
        if (a != b && K.block<6, 6>(6 * static_cast<Eigen::Index>(a), 6 * static_cast<Eigen::Index>(b)).cwiseAbs().maxCoeff() > 0.0)
          throw ConfigError("coral-rao: lines join bodies '" + mm.models[a].name + "' and '" + mm.models[b].name +
                            "': the coupling stiffness between bodies is not supported by the frequency model yet "
                            "(coral-static --moored gives the full 6N x 6N matrix)");
      const auto o = static_cast<Eigen::Index>(6 * a);
      const Mat6 kb = K.block<6, 6>(o, o);
      io::BodySpec& bs = c.bodies[static_cast<size_t>(mm.bodies[a])];
      // linear_stiffness is in body axes (frequency_model: t K t^T); the line stiffness is inertial
      const Mat6 t = block_rotation(rotation_from_euler(bs.orientation_deg * kDegToRad));
      bs.linear_stiffness += t.transpose() * kb * t;
      io::Json o1 = io::Json::object();
      o1["name"] = bs.name;
      o1["stiffness_diagonal"] = vec_json(kb.diagonal());
      o1["offset_m"] = vec_json(eq.offset.segment<3>(o));
      o1["rotation_vector_rad"] = vec_json(eq.offset.segment<3>(o + 3));
      o1["mean_environmental_load"] = vec_json(mm.mean_loads[a].total());
      io::Json rows = io::Json::array();
      for (int i = 0; i < 6; ++i) rows.push_back(vec_json(kb.row(i).transpose()));
      o1["stiffness"] = rows;
      jb.push_back(o1);
      log::info("coral-rao: mooring of body '" + bs.name + "' from its lines at equilibrium: K11 " +
                format_number(kb(0, 0), 6) + " N/m, K22 " + format_number(kb(1, 1), 6) + " N/m, K33 " +
                format_number(kb(2, 2), 6) + " N/m");
    }
    j["sea_state"] = sea_state.empty() ? io::Json("calm") : io::Json(sea_state);
    j["bodies"] = jb;
    j["equilibrium_newton_iterations"] = static_cast<double>(eq.iterations);
    j["lines"] = static_cast<double>(mm.network->size());
  } else if (!sea_state.empty()) {
    log::warning("--mooring-sea-state is only used with mooring from lines");
  }
  r.json = j;
  return r;
}

}  // namespace coral::app
