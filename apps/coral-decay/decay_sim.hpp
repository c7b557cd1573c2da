#pragma once
/// Free-decay runs of a case with sim::Simulator: one run per test (body, DOF), calm water unless
/// analysis.decay.sea_state names a sea state, started from the static equilibrium and released
/// from an initial offset (or from the static offset under a force along the DOF).
#include <functional>
#include <string>
#include <vector>

#include "coral/io/case_model.hpp"
#include "decay_run.hpp"

namespace coral::app {

/// Undamped natural periods of coral-rao (freq::natural_modes of the frequency model) by
/// (body, dominant DOF): periods[6 b + dof], NaN where no mode is dominated by that DOF or the
/// frequency model cannot be built (note set).
std::vector<double> rao_natural_periods(const io::Case& c, std::string& note);

/// The tests of the case: analysis.decay.tests, or every DOF of every body with the default offsets.
std::vector<io::DecayTestSpec> decay_tests(const io::Case& c);

/// Runs one test. duration/dt resolved from the spec and the coral-rao period (see case_decay.hpp).
DecayRecord simulate_decay(const io::Case& c, const io::DecayTestSpec& test, double rao_period,
                           const std::function<void(const std::string&)>& progress);

}  // namespace coral::app
