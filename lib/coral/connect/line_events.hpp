#pragma once
/// Tendon / line events (`events:`, THEORY-NOTES §7): the condition logic the simulator calls once
/// per committed step with the monitored end tension. The disconnection itself (freeing the line
/// end, the unlatch down-stroke against friction, the non-transient variant that removes the line
/// before statics) belongs to the simulator and the line model.
///
/// Conditions: time_s (fires at the first step with t ≥ t_e), tension_above / tension_below (first
/// step with T > T_e / T < T_e), max/min_tension_between_s [t₀, t₁] (the instant of the largest /
/// smallest tension inside the window — known only from a history: resolve() takes the intact-run
/// time series, e.g. a first pass, and turns the condition into a time condition).
#include <span>
#include <string>

#include "coral/io/case_connectors.hpp"

namespace coral::connect {

class EventTrigger {
 public:
  explicit EventTrigger(const io::EventSpec& spec);
  const io::EventSpec& spec() const { return spec_; }
  /// True for a window condition that has not been resolved from a history yet.
  bool needs_history() const { return window_ && !resolved_; }
  /// Resolves a window condition from a tension history (times ascending) [s], [N]. Throws
  /// ConfigError when the window holds no sample.
  void resolve(std::span<const double> t, std::span<const double> tension);
  /// Call at every committed step; returns true exactly once, at the step the event fires.
  /// An unresolved window condition never fires.
  bool update(double t, double tension);
  bool fired() const { return fired_; }
  double fire_time() const { return fire_time_; }        ///< [s]
  double fire_tension() const { return fire_tension_; }  ///< [N] at the instant
  /// The time at which a time (or resolved window) condition fires [s].
  double trigger_time() const { return time_; }

 private:
  io::EventSpec spec_;
  bool window_ = false, resolved_ = false, fired_ = false;
  double time_ = 0.0, fire_time_ = 0.0, fire_tension_ = 0.0;
};

}  // namespace coral::connect
