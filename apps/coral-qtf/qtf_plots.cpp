#include "qtf_plots.hpp"

#include <cctype>
#include <cmath>

#include "coral/core/text.hpp"
#include "common/file_names.hpp"
#include "coral/report/plot.hpp"

namespace coral::app {

namespace {


void heat_map(io::OutputSet& out, const QtfGroup& g, size_t b) {
  const hydro::QtfTable& t = *g.difference;
  const size_t dof = 6 * g.db_body[b];
  report::HeatMap m;
  m.title = "|Q-| surge of " + g.body_names[b] + " (" + t.source + ", heading " + format_number(t.headings_deg[0], 4) + " deg)";
  m.xlabel = "ω₁ [rad/s]";
  m.ylabel = "ω₂ [rad/s]";
  m.zlabel = "|Q⁻| [N/m²]";
  m.x = t.omega;
  m.y = t.omega;
  m.z = t.q[0][dof].cwiseAbs();
  const std::string stem = "qtf_surge_" + file_safe(g.body_names[b]);
  report::write_heat_map(m, out.reserve(stem + ".png"), out.reserve(stem + ".svg"));
}

void drift_panel(io::OutputSet& out, const QtfGroup& g, size_t b) {
  const hydro::HydroDatabase& db = *g.db;
  report::Panel p;
  p.rows = 2;
  p.cols = 3;
  p.title = "Mean drift coefficients of " + g.body_names[b] + " (unidirectional, first heading)";
  for (size_t j = 0; j < 6; ++j) {
    const size_t dof = 6 * g.db_body[b] + j;
    report::Figure f;
    f.title = dof_name(static_cast<int>(j));
    f.xlabel = "Period [s]";
    f.ylabel = std::string("Drift [") + (j < 3 ? "N/m²" : "N·m/m²") + "]";
    for (hydro::DriftMethod m : {hydro::DriftMethod::kControlSurface, hydro::DriftMethod::kMomentum,
                                 hydro::DriftMethod::kPressure}) {
      if (!db.has_mean_drift(m)) continue;
      const hydro::MeanDrift& d = db.mean_drift(m);
      if (!d.present(static_cast<Eigen::Index>(dof)) || d.headings_deg.empty()) continue;
      report::Series s;
      s.label = "." + hydro::wamit_extension(m) + " " + hydro::to_string(m);
      for (size_t k = 0; k < d.omega.size(); ++k) {
        s.x.push_back(kTwoPi / d.omega[k]);
        s.y.push_back(d.force[0][k](static_cast<Eigen::Index>(dof)).real());
      }
      f.series.push_back(std::move(s));
    }
    if (db.has_qtf(hydro::QtfKind::kDifference)) {
      const hydro::Qtf& q = db.qtf(hydro::QtfKind::kDifference);
      report::Series s;
      s.label = ".12d diagonal";
      s.style = report::SeriesStyle::kLinesPoints;
      for (size_t k = 0; k < q.omega.size(); ++k) {
        s.x.push_back(kTwoPi / q.omega[k]);
        const auto kk = static_cast<Eigen::Index>(k);
        s.y.push_back(q.q[0][dof](kk, kk).real());
      }
      f.series.push_back(std::move(s));
    }
    if (f.series.empty()) {
      report::Series s;
      s.label = "no data";
      s.x = {0.0, 1.0};
      s.y = {0.0, 0.0};
      f.series.push_back(s);
    }
    p.figures.push_back(std::move(f));
  }
  const std::string stem = "drift_" + file_safe(g.body_names[b]);
  report::write_panel(p, out.reserve(stem + ".png"), out.reserve(stem + ".svg"));
}

void spectra_panel(io::OutputSet& out, const QtfGroup& g, size_t gi, size_t b, const QtfSeaResult& s, bool slow) {
  const hydro::SecondOrderSpectra& sp = s.spectra[gi];
  const auto& x = slow ? sp.mu : sp.sigma;
  const auto& v = slow ? sp.slow : sp.sum;
  if (x.empty() || v.empty()) return;
  report::Panel p;
  p.rows = 2;
  p.cols = 3;
  p.title = std::string(slow ? "Slow-drift" : "Sum-frequency") + " force spectra of " + g.body_names[b] + " in " + s.name +
            " (" + s.spectrum + ")";
  for (size_t j = 0; j < 6; ++j) {
    const size_t slot = 6 * b + j;
    report::Figure f;
    const double sd = slow ? sp.slow_std[slot] : sp.sum_std[slot];
    f.title = std::string(dof_name(static_cast<int>(j))) + ": std " + format_number(sd, 3) + " " + force_unit(j);
    f.xlabel = slow ? "μ [rad/s]" : "ω₁+ω₂ [rad/s]";
    f.ylabel = std::string("S_F [") + (j < 3 ? "N²·s/rad" : "(N·m)²·s/rad") + "]";
    report::Series ser;
    ser.label = dof_name(static_cast<int>(j));
    ser.x = x;
    ser.y = v[slot];
    f.series.push_back(std::move(ser));
    f.legend = report::LegendPosition::kNone;
    p.figures.push_back(std::move(f));
  }
  const std::string stem = std::string(slow ? "slow_drift_" : "sum_frequency_") + file_safe(s.name) + "_" + file_safe(g.body_names[b]);
  report::write_panel(p, out.reserve(stem + ".png"), out.reserve(stem + ".svg"));
}

}  // namespace

void write_qtf_plots(io::OutputSet& out, const std::vector<QtfGroup>& groups, const std::vector<QtfSeaResult>& seas) {
  for (size_t gi = 0; gi < groups.size(); ++gi) {
    const QtfGroup& g = groups[gi];
    for (size_t b = 0; b < g.body_names.size(); ++b) {
      if (g.difference && g.difference->omega.size() >= 2) heat_map(out, g, b);
      drift_panel(out, g, b);
      for (const auto& s : seas) {
        if (s.regular) continue;
        spectra_panel(out, g, gi, b, s, true);
        spectra_panel(out, g, gi, b, s, false);
      }
    }
  }
}

}  // namespace coral::app
