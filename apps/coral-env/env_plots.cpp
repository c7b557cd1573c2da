#include "env_plots.hpp"

#include <algorithm>
#include <cctype>
#include <cmath>

#include "coral/core/text.hpp"
#include "common/file_names.hpp"
#include "coral/report/plot.hpp"

namespace coral::app {

namespace {


report::Figure history(const std::vector<double>& x, double dt, double excerpt, const std::string& title,
                       const std::string& ylabel) {
  report::Figure f;
  f.title = title;
  f.xlabel = "Time [s]";
  f.ylabel = ylabel;
  f.legend = report::LegendPosition::kNone;
  report::Series s;
  const size_t n = std::min(x.size(), static_cast<size_t>(excerpt / dt) + 1);
  for (size_t j = 0; j < n; ++j) {
    s.x.push_back(static_cast<double>(j) * dt);
    s.y.push_back(x[j]);
  }
  f.series.push_back(std::move(s));
  return f;
}

report::Figure spectrum(const SpectrumCheck& c, const std::string& title, const std::string& ylabel, bool log) {
  report::Figure f;
  f.title = title;
  f.xlabel = "ω [rad/s]";
  f.ylabel = ylabel;
  f.log_x = f.log_y = log;
  auto series = [&](const std::string& label, const std::vector<double>& y, const char* colour) {
    report::Series s;
    s.label = label;
    for (size_t k = 1; k < c.welch.omega.size(); ++k) {
      s.x.push_back(c.welch.omega[k]);
      s.y.push_back(y[k]);
    }
    s.colour = colour;
    f.series.push_back(std::move(s));
  };
  series("realised (Welch)", c.welch.density, "#1f77b4");
  series("target", c.target, "black");
  series("90 % band", c.lower, "#999999");
  series("90 % band (upper)", c.upper, "#999999");
  if (log) {  // up to 1.5 x the cut-off, and down to 1e-3 of the smallest in-band target
    double wmax = 0.0, smin = 0.0;
    for (size_t k = 1; k < c.target.size(); ++k)
      if (c.target[k] > 0) {
        wmax = c.welch.omega[k];
        smin = smin > 0 ? std::min(smin, c.target[k]) : c.target[k];
      }
    if (wmax > 0) f.x_range = report::Range{c.welch.omega[1], std::min(1.5 * wmax, c.welch.omega.back())};
    if (smin > 0) {
      double smax = 0.0;
      for (size_t k = 1; k < c.target.size(); ++k) smax = std::max({smax, c.upper[k], c.welch.density[k]});
      f.y_range = report::Range{1e-3 * smin, 2.0 * smax};
    }
  } else {
    double wmax = 0.0, peak = 0.0;
    for (double v : c.target) peak = std::max(peak, v);
    for (size_t k = 0; k < c.target.size(); ++k)
      if (c.target[k] > 1e-3 * peak || c.welch.density[k] > 1e-3 * peak) wmax = c.welch.omega[k];
    if (wmax > 0) f.x_range = report::Range{0.0, 1.1 * wmax};
  }
  return f;
}

}  // namespace

void write_env_plots(io::OutputSet& out, const std::vector<WaveResult>& waves, const std::vector<WindResult>& winds,
                     double dt, double excerpt) {
  for (const auto& w : waves) {
    report::Panel p;
    p.rows = 1;
    p.cols = 2;
    p.title = "Waves of " + w.sea.name + ": " + w.sea.spectrum->describe() + ", Hs realised " +
              format_number(4.0 * w.stats.std, 4) + " m";
    p.figures.push_back(history(w.eta, dt, excerpt, "Elevation at the origin", "η [m]"));
    p.figures.push_back(spectrum(w.spectrum, "Wave spectrum", "S [m²·s/rad]", false));
    const std::string stem = "waves_" + file_safe(w.sea.name);
    report::write_panel(p, out.reserve(stem + ".png"), out.reserve(stem + ".svg"));
  }
  for (const auto& w : winds) {
    report::Panel p;
    p.rows = 1;
    p.cols = w.wind.spectrum ? 2 : 1;
    p.title = "Wind of " + w.name + " at " + format_number(w.wind.height, 4) + " m: mean " + format_number(w.stats.mean, 4) +
              " m/s, TI " + format_number(w.stats.mean > 0 ? w.stats.std / w.stats.mean : 0.0, 3);
    p.figures.push_back(history(w.speed, dt, excerpt, "Wind speed", "V [m/s]"));
    if (w.wind.spectrum) p.figures.push_back(spectrum(w.spectrum, "Wind spectrum", "S [(m/s)²·s/rad]", true));
    const std::string stem = "wind_" + file_safe(w.name);
    report::write_panel(p, out.reserve(stem + ".png"), out.reserve(stem + ".svg"));
  }
}

}  // namespace coral::app
