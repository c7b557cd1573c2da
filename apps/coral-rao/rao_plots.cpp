#include "rao_plots.hpp"

#include <cctype>
#include <cmath>

#include "coral/core/text.hpp"
#include "common/file_names.hpp"
#include "coral/report/plot.hpp"

namespace coral::app {

namespace {


void write_panel(io::OutputSet& out, const report::Panel& p, const std::string& stem) {
  report::write_panel(p, out.reserve(stem + ".png"), out.reserve(stem + ".svg"));
}

}  // namespace

void write_rao_plots(io::OutputSet& out, const std::vector<RaoSet>& sets, const std::vector<SeaResult>& seas,
                     const std::vector<double>& omega, const std::vector<double>& headings_deg,
                     const std::vector<freq::ResponseChannel>& channels, const std::vector<freq::NaturalMode>& modes,
                     const freq::FrequencySystem& sys) {
  std::vector<double> period;
  for (double w : omega) period.push_back(kTwoPi / w);
  for (size_t b = 0; b < sys.nbody(); ++b) {
    const std::string& body = sys.bodies()[b].name;
    for (const auto& set : sets) {
      report::Panel panel;
      panel.rows = 2;
      panel.cols = 3;
      panel.title = "RAOs of " + body + (set.sea_state == "none" ? " (no drag)" : " (drag linearised for " + set.sea_state + ")");
      for (int d = 0; d < 6; ++d) {
        const freq::ResponseChannel& ch = channels[6 * b + static_cast<size_t>(d)];
        report::Figure f;
        f.title = std::string(dof_name(d)) + " RAO";
        f.xlabel = "Period [s]";
        f.ylabel = "Amplitude [" + ch.rao_unit + "]";
        f.log_x = period.front() / period.back() > 20.0;  // wide period ranges read better on a log axis
        for (size_t h = 0; h < headings_deg.size(); ++h) {
          report::Series s;
          s.label = "heading " + format_number(headings_deg[h], 4) + " deg";
          s.x = period;
          for (size_t k = 0; k < omega.size(); ++k)
            s.y.push_back(std::abs(ch.value(set.x[h].col(static_cast<Eigen::Index>(k)), omega[k])));
          f.series.push_back(std::move(s));
        }
        for (const auto& m : modes)
          if (m.body == static_cast<int>(b) && m.dof == d && std::isfinite(m.period) && m.period >= period.back() &&
              m.period <= period.front())
            f.markers.push_back({report::Marker::Orientation::kVertical, m.period,
                                 "Tn " + format_number(m.period, 4) + " s", report::Axis::kY1, std::nullopt});
        if (headings_deg.size() == 1) f.legend = report::LegendPosition::kNone;
        panel.figures.push_back(std::move(f));
      }
      write_panel(out, panel, "rao_" + file_safe(body) + (set.sea_state == "none" ? "" : "_" + file_safe(set.sea_state)));
    }
    for (const auto& s : seas) {
      if (s.regular) continue;
      report::Panel panel;
      panel.rows = 2;
      panel.cols = 3;
      panel.title = "Response spectra of " + body + " in " + s.name + " (" + s.sea->spectrum->describe() + ")";
      for (int d = 0; d < 6; ++d) {
        const size_t ci = 6 * b + static_cast<size_t>(d);
        const freq::ResponseChannel& ch = channels[ci];
        report::Figure f;
        f.title = std::string(dof_name(d)) + ": std " + format_number(s.response[ci].stats.sigma, 3) + " " + ch.unit;
        f.xlabel = "Frequency [rad/s]";
        f.ylabel = "S [" + ch.unit + "^2 s/rad]";
        report::Series ser;
        ser.label = ch.quantity;
        ser.x = s.sea->input.omega;
        ser.y = s.response[ci].spectrum;
        f.series.push_back(std::move(ser));
        f.legend = report::LegendPosition::kNone;
        panel.figures.push_back(std::move(f));
      }
      write_panel(out, panel, "response_" + file_safe(s.name) + "_" + file_safe(body));
    }
  }
}

}  // namespace coral::app
