#include "coral/post/channel_table.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

#include "coral/core/text.hpp"

namespace coral::post {

const std::vector<std::string>& statistics_csv_header() {
  static const std::vector<std::string> h = {"channel", "unit", "mean", "std", "min", "max", "mpm_3h"};
  return h;
}

ChannelStatistics channel_statistics(const std::string& channel, const std::string& unit, std::span<const double> x,
                                     double dt, double t0, double ramp_end, const ExtremeOptions& options) {
  if (!(dt > 0.0)) throw std::invalid_argument("channel_statistics(" + channel + "): dt must be > 0");
  size_t j0 = 0;
  if (ramp_end > t0) j0 = static_cast<size_t>(std::ceil((ramp_end - t0) / dt - 1e-9));
  if (j0 > x.size() || x.size() - j0 < 4)
    throw std::invalid_argument("channel_statistics(" + channel + "): fewer than 4 samples after the ramp (t >= " +
                                std::to_string(ramp_end) + " s)");
  const auto r = x.subspan(j0);
  ChannelStatistics c;
  c.channel = channel;
  c.unit = unit;
  c.samples = r.size();
  double sum = 0.0;
  c.min = c.max = r[0];
  for (double v : r) {
    sum += v;
    c.min = std::min(c.min, v);
    c.max = std::max(c.max, v);
  }
  c.mean = sum / static_cast<double>(r.size());
  double var = 0.0;
  for (double v : r) var += (v - c.mean) * (v - c.mean);
  c.std = std::sqrt(var / static_cast<double>(r.size()));
  if (!std::isfinite(c.mean) || !std::isfinite(c.std)) {
    c.mpm_3h = std::numeric_limits<double>::quiet_NaN();
    c.extreme.method = "none";
    c.extreme.note = "non-finite samples";
    return c;
  }
  c.extreme = estimate_extreme(r, dt, options);
  c.mpm_3h = c.extreme.mpm;
  return c;
}

ChannelStatistics channel_statistics(const std::string& channel, const std::string& unit,
                                     std::span<const double> time, std::span<const double> x, double ramp_end,
                                     const ExtremeOptions& options) {
  if (time.size() != x.size() || time.size() < 2)
    throw std::invalid_argument("channel_statistics(" + channel + "): time and values differ in size or < 2 samples");
  const double dt = (time.back() - time.front()) / static_cast<double>(time.size() - 1);
  if (!(dt > 0.0)) throw std::invalid_argument("channel_statistics(" + channel + "): time not ascending");
  for (size_t j = 0; j < time.size(); ++j)
    if (std::abs(time[j] - (time[0] + static_cast<double>(j) * dt)) > 1e-6 * dt)
      throw std::invalid_argument("channel_statistics(" + channel + "): time step not uniform at sample " +
                                  std::to_string(j));
  return channel_statistics(channel, unit, x, dt, time[0], ramp_end, options);
}

namespace {
/// RFC 4180 quoting of a text cell (post does not depend on io).
std::string quote(const std::string& s) {
  if (s.find_first_of(",\"\n\r") == std::string::npos) return s;
  std::string q = "\"";
  for (char ch : s) q += ch == '"' ? std::string("\"\"") : std::string(1, ch);
  return q + "\"";
}
}  // namespace

void write_statistics_csv(std::ostream& out, const std::vector<ChannelStatistics>& rows) {
  const auto& h = statistics_csv_header();
  for (size_t i = 0; i < h.size(); ++i) out << (i ? "," : "") << h[i];
  out << "\n";
  for (const auto& r : rows) {
    out << quote(r.channel) << ',' << quote(r.unit);
    for (double v : {r.mean, r.std, r.min, r.max, r.mpm_3h}) out << ',' << format_number(v, 10);
    out << "\n";
  }
}

}  // namespace coral::post
