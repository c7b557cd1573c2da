#include "qtf_outputs.hpp"

#include <cmath>

#include "coral/core/text.hpp"
#include "coral/io/csv.hpp"

namespace coral::app {

namespace {

std::string drift_unit(size_t dof) { return dof % 6 < 3 ? "N/m^2" : "N m/m^2"; }


double std_of(const VecX& v) {
  if (v.size() == 0) return 0.0;
  const double m = v.mean();
  return std::sqrt((v.array() - m).square().mean());
}

}  // namespace

void write_drift_csv(io::OutputSet& out, const std::vector<QtfGroup>& groups) {
  io::CsvWriter w(out.open("drift.csv"),
                  {"source", "heading_deg", "omega_rad_s", "period_s", "body", "dof", "unit", "drift"});
  for (const auto& g : groups) {
    const hydro::HydroDatabase& db = *g.db;
    for (hydro::DriftMethod m : {hydro::DriftMethod::kControlSurface, hydro::DriftMethod::kMomentum,
                                 hydro::DriftMethod::kPressure}) {
      if (!db.has_mean_drift(m)) continue;
      const hydro::MeanDrift& d = db.mean_drift(m);
      const std::string src = hydro::to_string(m) + " (." + hydro::wamit_extension(m) + ")";
      for (size_t p = 0; p < d.headings_deg.size(); ++p) {
        if (std::abs(d.headings_deg[p][0] - d.headings_deg[p][1]) > 1e-9) continue;
        for (size_t k = 0; k < d.omega.size(); ++k)
          for (size_t b = 0; b < g.body_names.size(); ++b)
            for (size_t j = 0; j < 6; ++j) {
              const size_t dof = 6 * g.db_body[b] + j;
              if (!d.present(static_cast<Eigen::Index>(dof))) continue;
              w.row({src, d.headings_deg[p][0], d.omega[k], kTwoPi / d.omega[k], g.body_names[b], dof_name(static_cast<int>(j)),
                     drift_unit(j), d.force[p][k](static_cast<Eigen::Index>(dof)).real()});
            }
      }
    }
    if (db.has_qtf(hydro::QtfKind::kDifference)) {
      const hydro::QtfTable t = hydro::qtf_table(db.qtf(hydro::QtfKind::kDifference));
      for (size_t h = 0; h < t.headings_deg.size(); ++h)
        for (size_t k = 0; k < t.omega.size(); ++k)
          for (size_t b = 0; b < g.body_names.size(); ++b)
            for (size_t j = 0; j < 6; ++j) {
              const size_t dof = 6 * g.db_body[b] + j;
              if (!t.present(static_cast<Eigen::Index>(dof))) continue;
              const auto kk = static_cast<Eigen::Index>(k);
              w.row({std::string("qtf_diagonal (.12d)"), t.headings_deg[h], t.omega[k], kTwoPi / t.omega[k], g.body_names[b],
                     dof_name(static_cast<int>(j)), drift_unit(j), t.q[h][dof](kk, kk).real()});
            }
    }
  }
}

void write_force_spectra_csv(io::OutputSet& out, const std::vector<QtfGroup>& groups,
                             const std::vector<QtfSeaResult>& seas) {
  std::vector<std::string> header{"sea_state", "kind", "frequency_rad_s"};
  for (const auto& g : groups)
    for (size_t b = 0; b < g.body_names.size(); ++b)
      for (size_t j = 0; j < 6; ++j) header.push_back(dof_column(g.body_names[b], j));
  io::CsvWriter w(out.open("force_spectra.csv"), header);
  for (const auto& s : seas) {
    if (s.regular) continue;
    for (int kind = 0; kind < 2; ++kind) {
      // all groups share the sea grid: mu / sigma from the first group that has the kind
      const std::vector<double>* x = nullptr;
      for (const auto& sp : s.spectra)
        if (!(kind == 0 ? sp.mu : sp.sigma).empty()) x = &(kind == 0 ? sp.mu : sp.sigma);
      if (!x) continue;
      for (size_t k = 0; k < x->size(); ++k) {
        std::vector<io::CsvWriter::Cell> row{s.name, std::string(kind == 0 ? "slow_drift" : "sum_frequency"), (*x)[k]};
        for (const auto& sp : s.spectra) {
          const auto& v = kind == 0 ? sp.slow : sp.sum;
          for (size_t d = 0; d < sp.dofs.size(); ++d) row.push_back(v.empty() ? 0.0 : v[d][k]);
        }
        w.row(row);
      }
    }
  }
}

void write_force_csv(io::OutputSet& out, const std::vector<QtfGroup>& groups, const QtfRealisation& rec) {
  std::vector<std::string> header{"time_s"};
  for (const auto& g : groups)
    for (size_t b = 0; b < g.body_names.size(); ++b)
      for (size_t j = 0; j < 6; ++j) header.push_back(dof_column(g.body_names[b], j));
  io::CsvWriter w(out.open("qtf_force.csv"), header);
  const size_t nt = rec.records.front().time.size();
  std::vector<io::CsvWriter::Cell> row(header.size());
  for (size_t k = 0; k < nt; ++k) {
    size_t c = 0;
    row[c++] = rec.records.front().time[k];
    for (const auto& r : rec.records)
      for (size_t d = 0; d < r.dofs.size(); ++d) {
        const auto kk = static_cast<Eigen::Index>(k);
        double v = 0;
        if (!r.difference.empty()) v += r.difference[d][kk];
        if (!r.sum.empty()) v += r.sum[d][kk];
        row[c++] = v;
      }
    w.row(row);
  }
}

io::Json qtf_summary(const io::Case& c, const CommonOptions& common, const QtfRunOptions& opt,
                     const std::vector<QtfGroup>& groups, const std::vector<QtfSeaResult>& seas,
                     const QtfRealisation* rec) {
  io::Json j = io::Json::object();
  j["tool"] = "coral-qtf";
  j["case"] = c.name;
  j["command"] = command_line(common);
  j["convention"] =
      "F2(t) = Re sum_ij A_i A_j* Q-(wi,wj) e^{i(wi-wj)t} + Re sum_ij A_i A_j Q+(wi,wj) e^{i(wi+wj)t} (WAMIT definition, "
      "no extra factor); S_F-(mu) = 8 int S(w) S(w+mu) |Q-(w,w+mu)|^2 dw";
  io::Json gj = io::Json::array();
  for (const auto& g : groups) {
    io::Json o = io::Json::object();
    o["source"] = g.db->source();
    io::Json names = io::Json::array();
    for (const auto& n : g.body_names) names.push_back(n);
    o["bodies"] = names;
    o["difference_frequency"] = g.method;
    o["sum_frequency"] = g.sum ? io::Json(g.sum->source) : io::Json();
    o["newman_form"] = g.difference && g.difference->newman ? io::Json(hydro::to_string(opt.newman_form)) : io::Json();
    io::Json notes = io::Json::array();
    for (const auto& n : g.notes) notes.push_back(n);
    o["notes"] = notes;
    gj.push_back(o);
  }
  j["wamit"] = gj;
  io::Json sj = io::Json::object();
  for (const auto& s : seas) {
    io::Json o = io::Json::object();
    o["spectrum"] = s.spectrum;
    o["spreading"] = s.spreading;
    o["method"] = groups.size() == 1 ? io::Json(groups.front().method) : io::Json("see wamit[]");
    bool diag = false;
    io::Json bodies = io::Json::object();
    for (size_t gi = 0; gi < groups.size(); ++gi) {
      const QtfGroup& g = groups[gi];
      for (size_t b = 0; b < g.body_names.size(); ++b) {
        io::Json bo = io::Json::object();
        for (size_t k = 0; k < 6; ++k) {
          const size_t slot = 6 * b + k;
          io::Json d = io::Json::object();
          d["unit"] = force_unit(k);
          if (s.regular) {
            d["mean_drift"] = s.regular_mean[gi][slot];
            d["slow_drift_std"] = 0.0;
            d["sum_frequency_std"] = g.sum ? io::Json(s.regular_sum_std[gi][slot]) : io::Json();
          } else {
            const auto& sp = s.spectra[gi];
            diag = diag || sp.diagonal_heading;
            d["mean_drift"] = io::Json(sp.mean[slot]);
            d["slow_drift_std"] = g.difference ? io::Json(sp.slow_std[slot]) : io::Json();
            d["sum_frequency_std"] = g.sum ? io::Json(sp.sum_std[slot]) : io::Json();
          }
          d["method"] = g.method;
          bo[dof_name(static_cast<int>(k))] = d;
        }
        bodies[g.body_names[b]] = bo;
      }
    }
    o["bodies"] = bodies;
    o["diagonal_heading_approximation"] = diag;
    io::Json notes = io::Json::array();
    for (const auto& n : s.notes) notes.push_back(n);
    o["notes"] = notes;
    sj[s.name] = o;
  }
  j["sea_states"] = sj;
  if (rec) {
    io::Json r = io::Json::object();
    r["sea_state"] = rec->sea_state;
    r["seed"] = rec->seed;
    r["wave_grid"] = rec->grid;
    r["components"] = rec->components;
    r["duration_s"] = rec->duration;
    r["dt_s"] = rec->dt;
    r["synthesis"] = rec->records.front().fft ? "inverse FFT on the record-length grid" : "direct double sum";
    r["synthesis_seconds"] = rec->seconds;
    r["diagonal_heading_approximation"] = rec->diagonal_heading;
    io::Json bodies = io::Json::object();
    for (size_t gi = 0; gi < groups.size(); ++gi) {
      const auto& g = groups[gi];
      const auto& rr = rec->records[gi];
      for (size_t b = 0; b < g.body_names.size(); ++b) {
        io::Json bo = io::Json::object();
        for (size_t k = 0; k < 6; ++k) {
          const size_t slot = 6 * b + k;
          io::Json d = io::Json::object();
          d["mean"] = rr.mean[slot];
          d["slow_drift_std"] = rr.difference.empty() ? io::Json() : io::Json(std_of(rr.difference[slot]));
          d["sum_frequency_std"] = rr.sum.empty() ? io::Json() : io::Json(std_of(rr.sum[slot]));
          bo[dof_name(static_cast<int>(k))] = d;
        }
        bodies[g.body_names[b]] = bo;
      }
    }
    r["bodies"] = bodies;
    io::Json notes = io::Json::array();
    for (const auto& n : rec->notes) notes.push_back(n);
    r["notes"] = notes;
    j["realisation"] = r;
  }
  return j;
}

}  // namespace coral::app
