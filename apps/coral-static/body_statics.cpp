#include "body_statics.hpp"

#include <cmath>

#include "common/frequency_model.hpp"
#include "coral/core/error.hpp"
#include "coral/core/rotation.hpp"
#include "coral/core/text.hpp"
#include "common/line_model_build.hpp"

namespace coral::app {

namespace {

Vec3 rotation_vector(const Mat3& r) {
  const Eigen::AngleAxisd aa(r);
  return aa.angle() * aa.axis();
}

Vec6 pose_offset(const MooredBody& b, const lines::BodyPose& p) {
  Vec6 q;
  q.head<3>() = p.position - b.rest.position;
  q.tail<3>() = rotation_vector(p.rotation * b.rest.rotation.transpose());
  return q;
}

}  // namespace

Vec3 rotation_deg(const MooredBody& b, const lines::BodyPose& pose) {
  return euler_from_rotation(pose.rotation * b.rest.rotation.transpose()) * kRadToDeg;
}

std::vector<MooredBody> build_moored_bodies(const io::Case& c, const std::string& sea_state,
                                            const std::string& remove_line) {
  bool removed = remove_line.empty();
  std::vector<std::vector<lines::BodyLine>> per_body(c.bodies.size());
  std::vector<std::vector<size_t>> index(c.bodies.size());
  for (size_t i = 0; i < c.lines.size(); ++i) {
    const io::LineSpec& s = c.lines[i];
    if (s.name == remove_line) {
      removed = true;
      continue;
    }
    const bool a = s.end_a.kind == io::LineEndSpec::Kind::kBody, bb = s.end_b.kind == io::LineEndSpec::Kind::kBody;
    if (!a && !bb) continue;
    if (a && bb)
      throw ConfigError("line '" + s.name + "' (" + s.where.str() +
                        ") joins two body points: moored-body statics handles lines from a body to a fixed point only");
    const io::LineEndSpec& e = a ? s.end_a : s.end_b;
    if (e.direction)
      throw ConfigError("line '" + s.name + "' (" + e.where.str() +
                        "): a clamped body end is not supported by moored-body statics (use a pinned end)");
    lines::BodyLine bl;
    bl.model = build_line_model(c, i, sea_state);
    bl.body_end = a ? 0 : 1;
    bl.point = e.position;
    const size_t k = static_cast<size_t>(c.body_index(e.body));
    per_body[k].push_back(std::move(bl));
    index[k].push_back(i);
  }
  if (!removed) throw InputError({c.file.string(), 0, "--remove-line"}, "no line named '" + remove_line + "'");
  const FrequencyModel fm = build_frequency_model(c);
  const double rho = c.environment.water_density, g = c.environment.gravity;
  std::vector<MooredBody> out;
  for (size_t k = 0; k < c.bodies.size(); ++k) {
    if (per_body[k].empty()) continue;
    const freq::BodyModel& bm = fm.system->bodies()[k];
    MooredBody b{c.bodies[k].name, k, index[k], lines::MooringSystem(std::move(per_body[k])), {}, {}, {}, 0.0, 0.0,
                 1.0, 1.0, ""};
    b.rest.position = bm.position;
    b.rest.rotation = bm.rotation;
    b.hydro_stiffness = fm.system->stiffness().block<6, 6>(6 * static_cast<Eigen::Index>(k), 6 * static_cast<Eigen::Index>(k));
    b.mass = bm.mass(0, 0);
    const Vec3 weight(0.0, 0.0, -b.mass * g);
    b.rest_load.head<3>() = weight;
    b.rest_load.tail<3>() = bm.cog.cross(weight);
    if (bm.members) {
      const hydro::MemberHydrostatics& h = bm.members->hydrostatics();
      b.displaced_volume = h.volume;
      const Vec3 buoy(0.0, 0.0, rho * g * h.volume);
      b.rest_load.head<3>() += buoy;
      b.rest_load.tail<3>() += h.centre_of_buoyancy.cross(buoy);
    }
    if (c.bodies[k].wamit) {
      // The WAMIT data hold no displaced volume: the body is taken as free floating at rest.
      b.rest_load.setZero();
      b.note = "WAMIT body: weight and buoyancy of the rest position are taken as balanced";
    }
    b.force_scale = b.mass * g + rho * g * b.displaced_volume + 1.0;
    for (size_t i = 0; i < b.mooring.size(); ++i) {
      b.length_scale = std::max(b.length_scale, b.mooring.line(i).point.norm());
      const lines::LineModel& m = b.mooring.line(i).model;
      for (const lines::LineElement& el : m.elements())
        b.force_scale += el.length * std::abs(m.types[static_cast<size_t>(el.type)].wet_weight(rho, g));
    }
    out.push_back(std::move(b));
  }
  return out;
}

BodyEquilibrium solve_body_equilibrium(MooredBody& b, const Vec6& external, const BodyEquilibrium* start) {
  BodyEquilibrium eq;
  eq.external = external;
  eq.pose = start ? start->pose : b.rest;
  if (start) b.mooring.set_start(start->mooring);
  auto residual = [&](const lines::BodyPose& p, bool stiffness, lines::MooringState& ms, Vec6& hl) {
    ms = b.mooring.evaluate(p, stiffness);
    hl = b.rest_load - b.hydro_stiffness * pose_offset(b, p);
    return Vec6(hl + ms.load + external);
  };
  auto norm = [&](const Vec6& gv) {
    return std::max(gv.head<3>().cwiseAbs().maxCoeff() / b.force_scale,
                    gv.tail<3>().cwiseAbs().maxCoeff() / (b.force_scale * b.length_scale));
  };
  auto merit = [&](const Vec6& gv) {  // 2-norm of the scaled residual: Newton's direction descends on it
    Vec6 sc = gv / b.force_scale;
    sc.tail<3>() /= b.length_scale;
    return sc.norm();
  };
  // Step limits [m, rad]: a fraction of the shortest line, 0.1 rad.
  double max_move = 1e300;
  for (size_t i = 0; i < b.mooring.size(); ++i) max_move = std::min(max_move, 0.05 * b.mooring.line(i).model.total_length());
  constexpr double kMaxTurn = 0.1;
  constexpr double kTolerance = 1e-9;
  constexpr double kStallTolerance = 1e-5;  // stagnation at the lines' round-off counts as converged
  constexpr int kMaxIterations = 100;
  Vec6 hl;
  Vec6 gv = residual(eq.pose, true, eq.mooring, hl);
  double nrm = norm(gv);
  for (int it = 0; it < kMaxIterations && nrm > kTolerance; ++it) {
    const Mat6 k = b.hydro_stiffness + eq.mooring.stiffness;
    const Eigen::FullPivLU<Mat6> lu(k);
    if (lu.rank() < 6)
      throw NumericalError("body '" + b.name + "': the restoring matrix (hydrostatics + mooring) is singular at iteration " +
                           std::to_string(it) + "; a degree of freedom has no stiffness");
    Vec6 dq = lu.solve(gv);
    const double limit = std::min(max_move / std::max(dq.head<3>().norm(), 1e-300),
                                  kMaxTurn / std::max(dq.tail<3>().norm(), 1e-300));
    if (limit < 1.0) dq *= limit;
    const double m0 = merit(gv);
    double t = 1.0;
    bool accepted = false;
    for (int ls = 0; ls < 30; ++ls) {
      lines::MooringState ms;
      Vec6 hlt;
      const lines::BodyPose pt = eq.pose.moved(t * dq);
      Vec6 gt;
      b.mooring.set_start(eq.mooring);  // every trial starts from the accepted line shapes
      try {
        gt = residual(pt, true, ms, hlt);
      } catch (const Error&) {  // a line fails or cannot reach at this trial pose: shorter step
        t *= 0.5;
        continue;
      }
      // A line in compression (a spurious FE branch of a chain folded on itself) rejects the trial.
      bool compressed = false;
      for (const lines::LineAtPose& lp : ms.lines)
        compressed = compressed || lp.solution.min_tension < -1e-3 * b.force_scale;
      if (compressed) {
        t *= 0.5;
        continue;
      }
      const double nt = norm(gt);
      if (merit(gt) < (1.0 - 1e-4 * t) * m0 || nt < kTolerance) {
        eq.pose = pt;
        eq.mooring = std::move(ms);
        hl = hlt;
        gv = gt;
        nrm = nt;
        accepted = true;
        break;
      }
      t *= 0.5;
    }
    ++eq.iterations;
    if (!accepted) {
      b.mooring.set_start(eq.mooring);
      break;
    }
  }
  if (!(nrm <= kStallTolerance))
    throw NumericalError("body '" + b.name + "': no static equilibrium (Newton stalled at scaled residual " +
                         format_number(nrm, 3) + " after " + std::to_string(eq.iterations) +
                         " iterations; external load too large for the mooring?)");
  eq.hydro_load = hl;
  eq.residual = gv;
  eq.offset = pose_offset(b, eq.pose);
  return eq;
}

}  // namespace coral::app
