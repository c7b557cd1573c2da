#include "coral/connect/line_events.hpp"

#include <sstream>

namespace coral::connect {

EventTrigger::EventTrigger(const io::EventSpec& spec) : spec_(spec) {
  using W = io::EventSpec::When;
  window_ = spec.when == W::kMaxBetween || spec.when == W::kMinBetween;
  time_ = spec.time;
}

void EventTrigger::resolve(std::span<const double> t, std::span<const double> tension) {
  if (!window_) return;
  const bool maximum = spec_.when == io::EventSpec::When::kMaxBetween;
  bool any = false;
  double best = 0.0;
  for (size_t i = 0; i < t.size() && i < tension.size(); ++i) {
    if (t[i] < spec_.t0 || t[i] > spec_.t1) continue;
    if (!any || (maximum ? tension[i] > best : tension[i] < best)) {
      best = tension[i];
      time_ = t[i];
      any = true;
    }
  }
  if (!any) {
    std::ostringstream m;
    m << spec_.where.str() << ": event on line '" << spec_.line << "': the tension history holds no sample in ["
      << spec_.t0 << ", " << spec_.t1 << "] s";
    throw ConfigError(m.str());
  }
  resolved_ = true;
}

bool EventTrigger::update(double t, double tension) {
  if (fired_ || !spec_.transient) return false;
  using W = io::EventSpec::When;
  bool fire = false;
  switch (spec_.when) {
    case W::kTime: fire = t >= time_ - 1e-9; break;
    case W::kTensionAbove: fire = tension > spec_.tension; break;
    case W::kTensionBelow: fire = tension < spec_.tension; break;
    case W::kMaxBetween:
    case W::kMinBetween: fire = resolved_ && t >= time_ - 1e-9; break;
  }
  if (fire) {
    fired_ = true;
    fire_time_ = t;
    fire_tension_ = tension;
  }
  return fire;
}

}  // namespace coral::connect
