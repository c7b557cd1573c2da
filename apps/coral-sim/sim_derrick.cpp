#include "sim_derrick.hpp"

#include <cmath>
#include <map>

#include "coral/core/error.hpp"
#include "coral/io/csv.hpp"
#include "coral/io/json.hpp"

namespace coral::app {

namespace {

io::Json num(double x) { return std::isfinite(x) ? io::Json(x) : io::Json(); }

int body_index(const sim::Simulator& s, const std::string& name, const SourceLocation& where) {
  for (size_t i = 0; i < s.body_count(); ++i)
    if (s.body_properties(i).name == name) return static_cast<int>(i);
  throw InputError(where, "analysis.derrick: body '" + name + "' is not in the simulation");
}

int column(const std::map<std::string, int>& cols, const std::string& name, const SourceLocation& where) {
  auto it = cols.find(name);
  if (it == cols.end()) throw InputError(where, "analysis.derrick: no output channel '" + name + "'");
  return it->second;
}

const io::BodySpec& case_body(const io::Case& c, const std::string& name) {
  for (const auto& b : c.bodies)
    if (b.name == name) return b;
  throw ConfigError("analysis.derrick: no case body '" + name + "'");
}

io::Json api_json(const post::Api4f& a) {
  io::Json j = io::Json::object();
  j["theta_max_deg"] = num(a.theta_max * 180.0 / kPi);
  j["z_max_m"] = num(a.z_max);
  j["period_theta_s"] = num(a.period_theta);
  j["period_z_s"] = num(a.period_z);
  j["horizontal_m_s2"] = num(a.horizontal);
  j["x_max_m"] = num(a.x_max);
  j["period_x_s"] = num(a.period_x);
  j["horizontal_with_surge_m_s2"] = num(a.horizontal_with_surge);
  j["vertical_m_s2"] = num(a.vertical);
  return j;
}

}  // namespace

std::unique_ptr<DerrickRecorder> DerrickRecorder::create(const io::Case& c, const SimModel& model,
                                                         const SimModelOptions& mo) {
  if (!c.derrick.defined) return nullptr;
  auto r = std::unique_ptr<DerrickRecorder>(new DerrickRecorder());
  r->spec_ = c.derrick;
  r->g_ = c.environment.gravity;
  r->sea_state_ = c.time.sea_state;
  const sim::Simulator& s = *model.simulator;
  const io::DerrickAnalysisSpec& d = c.derrick;
  std::map<std::string, int> cols;
  const auto& ch = s.channels();
  for (size_t i = 0; i < ch.size(); ++i) cols[ch[i].name] = static_cast<int>(i);
  r->row_.assign(ch.size(), 0.0);
  r->hull_ = body_index(s, d.hull, d.where);
  r->roll_column_ = column(cols, d.hull + ".roll", d.where);
  r->heave_column_ = column(cols, d.hull + ".heave", d.where);
  const io::SeaStateSpec* ss = c.sea_state_index(c.time.sea_state) >= 0
                                   ? &c.sea_states[static_cast<size_t>(c.sea_state_index(c.time.sea_state))]
                                   : nullptr;
  const bool wind = ss && ss->wind.spectrum != "none" && !model.wind_speed.empty();
  for (const auto& b : d.bodies) {
    Group gr;
    gr.name = b.body;
    gr.bodies.push_back(body_index(s, b.body, b.where));
    for (const auto& k : b.carries) gr.bodies.push_back(body_index(s, k, b.where));
    double weight = 0.0;
    for (int i : gr.bodies) {
      const auto& props = s.body_properties(static_cast<size_t>(i));
      weight += props.mass * r->g_;
      const io::BodySpec& bs = case_body(c, props.name);
      std::vector<sim::WindArea> areas;
      for (const auto& a : bs.wind_areas) {
        sim::WindArea w;
        w.centre = a.centre;
        w.coefficient = a.coefficient ? *a.coefficient : 0.5 * c.environment.air_density * a.cs * a.ch * a.area;
        areas.push_back(w);
      }
      if (wind && !areas.empty())
        gr.wind.push_back(std::make_unique<sim::WindLoad>("derrick.wind." + props.name, i, std::move(areas),
                                                          model.wind_speed, c.time.dt, ss->wind.heading_deg * kDegToRad,
                                                          c.time.ramp, mo.loads.wind_relative_velocity));
      else
        gr.wind.push_back(nullptr);
    }
    gr.footing_level = b.footing_level;
    gr.footings = b.footings;
    for (const auto& f : b.footings)
      gr.footing_columns.push_back({column(cols, f + ".fx", b.where), column(cols, f + ".fy", b.where),
                                    column(cols, f + ".fz", b.where)});
    gr.slip_axis = b.slip_axis;
    gr.weight_share = b.weight_share ? *b.weight_share : weight / static_cast<double>(b.footings.size());
    gr.fx.resize(b.footings.size());
    gr.fy.resize(b.footings.size());
    gr.fz.resize(b.footings.size());
    r->groups_.push_back(std::move(gr));
  }
  std::vector<std::string> pts = d.points;
  if (pts.empty())
    for (const auto& p : c.points) pts.push_back(p.name);
  for (const auto& name : pts) {
    Point p;
    p.name = name;
    p.column = column(cols, name + ".ax", d.where);
    for (const auto& ps : c.points)
      if (ps.name == name) {
        const Vec3 rel = ps.point - d.rotation_centre;  // hull frame (points on the hull)
        p.r = rel.norm();
        p.r_h = std::hypot(rel.x(), rel.y());
      }
    r->points_.push_back(std::move(p));
  }
  return r;
}

void DerrickRecorder::sample(const sim::Simulator& s) {
  s.channel_values(row_.data());
  time_.push_back(s.time());
  const double deg = kPi / 180.0;
  roll_.push_back(row_[static_cast<size_t>(roll_column_)] * deg);
  pitch_.push_back(row_[static_cast<size_t>(roll_column_) + 1] * deg);
  heave_.push_back(row_[static_cast<size_t>(heave_column_)]);
  surge_.push_back(row_[static_cast<size_t>(heave_column_) - 2]);
  sway_.push_back(row_[static_cast<size_t>(heave_column_) - 1]);
  const Mat3& hull = s.body(static_cast<size_t>(hull_)).rotation;
  const Vec3 up(0.0, 0.0, g_);
  for (auto& p : points_) {
    const auto k = static_cast<size_t>(p.column);
    const Vec3 a(row_[k], row_[k + 1], row_[k + 2]);
    // deck frame, the heeled weight included: a_eff = R_hᵀ (a + g e_z) − g e_z (g sin θ horizontally)
    const Vec3 e = hull.transpose() * (a + up) - up;
    p.ax.push_back(e.x());
    p.ay.push_back(e.y());
    p.az.push_back(e.z());
    p.kinematic_horizontal = std::max(p.kinematic_horizontal, std::hypot(a.x(), a.y()));
  }
  for (auto& gr : groups_) {
    const sim::BodyState& base = s.body(static_cast<size_t>(gr.bodies.front()));
    const Vec3 p = base.point(gr.footing_level);
    post::LoadBreakdown b;
    for (size_t k = 0; k < gr.bodies.size(); ++k) {
      const auto i = static_cast<size_t>(gr.bodies[k]);
      const sim::BodyState& st = s.body(i);
      const sim::RigidBody& rb = s.body_properties(i);
      post::DryBodyKinematics kin;
      kin.mass = rb.mass;
      kin.inertia_body = rb.inertia_cog;
      kin.rotation = st.rotation;
      const Vec3 c = st.rotation * rb.cog;
      kin.cog = st.position + c;
      kin.acceleration = st.acceleration + st.angular_acceleration.cross(c) +
                         st.angular_velocity.cross(st.angular_velocity.cross(c));
      kin.angular_velocity = st.angular_velocity;
      kin.angular_acceleration = st.angular_acceleration;
      Vec6 w = Vec6::Zero();
      if (gr.wind[k]) {
        const Vec6 fo = gr.wind[k]->body_force(st, s.time(), nullptr);  // about the body's reference point
        w << fo.head<3>(), fo.tail<3>() + (st.position - p).cross(Vec3(fo.head<3>()));
      }
      post::add_dry_body_loads(kin, p, w, hull, g_, b);
    }
    gr.record.push_back(b);
    for (size_t f = 0; f < gr.footing_columns.size(); ++f) {
      gr.fx[f].push_back(row_[static_cast<size_t>(gr.footing_columns[f][0])]);
      gr.fy[f].push_back(row_[static_cast<size_t>(gr.footing_columns[f][1])]);
      gr.fz[f].push_back(row_[static_cast<size_t>(gr.footing_columns[f][2])]);
    }
  }
}

void DerrickRecorder::write(io::OutputSet& out, double ramp_end) const {
  // time series (all samples)
  {
    std::vector<std::string> head{"time_s"};
    const char* comp[4] = {"inertia", "gravity", "wind", "total"};
    const char* q[6] = {"fx_N", "fy_N", "fz_N", "mx_Nm", "my_Nm", "mz_Nm"};
    for (const auto& gr : groups_)
      for (const char* c : comp)
        for (const char* k : q) head.push_back(gr.name + "." + c + "." + k);
    io::CsvWriter w(out.open("derrick_loads.csv"), head);
    std::vector<io::CsvWriter::Cell> cells;
    for (size_t j = 0; j < time_.size(); ++j) {
      cells.clear();
      cells.emplace_back(time_[j]);
      for (const auto& gr : groups_) {
        const post::LoadBreakdown& b = gr.record[j];
        for (const Vec6* v : {&b.inertia, &b.gravity, &b.wind, &b.total})
          for (int k = 0; k < 6; ++k) cells.emplace_back((*v)[k]);
      }
      w.row(cells);
    }
  }
  // records after the ramp, even length for the FFT
  size_t j0 = 0;
  while (j0 < time_.size() && time_[j0] < ramp_end) ++j0;
  size_t n = time_.size() - j0;
  n -= n % 2;
  io::Json j = io::Json::object();
  j["sea_state"] = sea_state_;
  j["samples"] = n;
  j["record_s"] = num(n > 1 ? time_[j0 + n - 1] - time_[j0] : 0.0);
  j["band_periods_s"] = io::Json::numbers({spec_.low_period, spec_.high_period});
  j["note"] = "maxima are record maxima after the ramp; a 3-hour record gives the 3-h maximum";
  if (n >= 8) {
    const double dt = (time_[j0 + n - 1] - time_[j0]) / static_cast<double>(n - 1);
    post::BandSplitter split(n, dt, spec_.low_period, spec_.high_period);
    auto tail = [&](const std::vector<double>& v) { return std::span<const double>(v.data() + j0, n); };
    const post::WaveMotion wm = wave_motion(split, tail(roll_), tail(pitch_), tail(heave_), tail(surge_), tail(sway_));
    io::Json motion = io::Json::object();
    motion["wave_tilt_max_deg"] = num(wm.theta_max * 180.0 / kPi);
    motion["wave_heave_max_m"] = num(wm.z_max);
    motion["wave_period_tilt_s"] = num(wm.period_theta);
    motion["wave_period_heave_s"] = num(wm.period_z);
    motion["wave_offset_max_m"] = num(wm.x_max);
    motion["wave_period_offset_s"] = num(wm.period_x);
    motion["natural_period_pitch_s"] = num(spec_.natural_pitch);
    motion["natural_period_heave_s"] = num(spec_.natural_heave);
    // per band (low, wave, high): RMS about the mean and periodogram peak period (tables 6.10-6.12)
    auto bands = [&](const char* key, const post::BandStatistics& b, double scale) {
      motion[std::string(key) + "_band_rms"] = io::Json::numbers({b.rms[0] * scale, b.rms[1] * scale, b.rms[2] * scale});
      motion[std::string(key) + "_band_peak_period_s"] =
          io::Json::numbers({b.peak_period[0], b.peak_period[1], b.peak_period[2]});
    };
    const double to_deg = 180.0 / kPi;
    bands("pitch_deg", post::band_statistics(split, tail(pitch_)), to_deg);
    bands("roll_deg", post::band_statistics(split, tail(roll_)), to_deg);
    bands("tilt_deg", post::band_statistics(split, tail(roll_), tail(pitch_)), to_deg);
    bands("heave_m", post::band_statistics(split, tail(heave_)), 1.0);
    j["hull_motion"] = motion;
    io::Json acc = io::Json::array();
    for (const auto& p : points_) {
      post::PointAccelerations a;
      a.point = p.name;
      band_maxima(split, tail(p.ax), tail(p.ay), tail(p.az), a);
      a.api_wave = post::api4f(p.r, p.r_h, wm.theta_max, wm.period_theta, wm.z_max, wm.period_z, g_, wm.x_max,
                               wm.period_x);
      // natural periods for pitch and heave; the surge term keeps its wave period (surge resonance is low-frequency)
      a.api_natural = post::api4f(p.r, p.r_h, wm.theta_max, spec_.natural_pitch, wm.z_max, spec_.natural_heave, g_,
                                  wm.x_max, wm.period_x);
      io::Json o = io::Json::object();
      o["point"] = p.name;
      o["r_m"] = num(p.r);
      o["coupled_horizontal_m_s2"] = num(a.coupled_horizontal);
      o["coupled_vertical_m_s2"] = num(a.coupled_vertical);
      o["kinematic_horizontal_m_s2"] = num(p.kinematic_horizontal);
      o["band_horizontal_m_s2"] =
          io::Json::numbers({a.band_horizontal[0], a.band_horizontal[1], a.band_horizontal[2]});
      o["band_vertical_m_s2"] = io::Json::numbers({a.band_vertical[0], a.band_vertical[1], a.band_vertical[2]});
      o["revised_horizontal_m_s2"] = num(a.revised_horizontal);
      o["revised_vertical_m_s2"] = num(a.revised_vertical);
      o["api4f_wave_period"] = api_json(a.api_wave);
      if (spec_.natural_pitch > 0.0 || spec_.natural_heave > 0.0) o["api4f_natural_period"] = api_json(a.api_natural);
      acc.push_back(o);
    }
    j["accelerations"] = acc;
  }
  io::Json bodies = io::Json::array();
  for (const auto& gr : groups_) {
    io::Json o = io::Json::object();
    o["body"] = gr.name;
    const std::span<const post::LoadBreakdown> rec(gr.record.data() + j0, gr.record.size() - j0);
    const post::BreakdownMaxima m = post::breakdown_maxima(rec);
    io::Json mx = io::Json::object();
    const auto& names = post::BreakdownMaxima::names();
    for (size_t q = 0; q < names.size(); ++q) {
      io::Json e = io::Json::object();
      e["inertia"] = num(m.inertia[q]);
      e["gravity"] = num(m.gravity[q]);
      e["wind"] = num(m.wind[q]);
      e["total"] = num(m.total[q]);
      e["sum_of_maxima"] = num(m.sum[q]);
      e["total_over_sum"] = num(m.ratio[q]);
      mx[names[q]] = e;
    }
    o["maxima_N_Nm"] = mx;
    auto cut = [&](const std::vector<std::vector<double>>& v) {
      std::vector<std::vector<double>> c;
      for (const auto& x : v) c.emplace_back(x.begin() + static_cast<long>(j0), x.end());
      return c;
    };
    const post::FootingDemand fd = post::footing_demand(cut(gr.fx), cut(gr.fy), cut(gr.fz), gr.slip_axis);
    auto fname = [&](int i) { return i >= 0 ? io::Json(gr.footings[static_cast<size_t>(i)]) : io::Json(); };
    io::Json dem = io::Json::object();
    dem["slip_axis"] = gr.slip_axis == 0 ? "x" : "y";
    dem["slip_N"] = num(fd.slip);
    dem["slip_at"] = fname(fd.slip_at);
    dem["shear_N"] = num(fd.shear);
    dem["shear_at"] = fname(fd.shear_at);
    dem["uplift_N"] = num(fd.uplift);
    dem["uplift_at"] = fname(fd.uplift_at);
    dem["weight_share_N"] = num(gr.weight_share);
    o["footing_demand"] = dem;
    if (spec_.bolts.defined) {
      const io::BoltSpec& bs = spec_.bolts;
      io::Json checks = io::Json::array();
      for (double t0 : bs.pretensions)
        for (double mu : bs.friction) {
          const post::BoltCheck bc = post::bolt_check(fd, t0, mu, bs.count, bs.shear_count, bs.tensile_capacity,
                                                      bs.shear_capacity, gr.weight_share);
          io::Json e = io::Json::object();
          e["pretension_N"] = num(t0);
          e["friction"] = num(mu);
          e["slip_capacity_N"] = num(bc.slip_capacity);
          e["slip_sf"] = num(bc.slip_sf);
          e["shear_capacity_N"] = num(bc.shear_capacity);
          e["shear_sf"] = num(bc.shear_sf);
          e["tension_per_bolt_N"] = num(bc.tension_per_bolt);
          e["tensile_capacity_per_bolt_N"] = num(bc.tensile_capacity);
          e["tensile_sf"] = num(bc.tensile_sf);  // null = no uplift (infinite)
          e["below_one"] = bc.below_one;
          checks.push_back(e);
        }
      o["bolt_checks"] = checks;
    }
    bodies.push_back(o);
  }
  j["bodies"] = bodies;
  out.open("derrick.json") << j.dump() << "\n";
}

}  // namespace coral::app
