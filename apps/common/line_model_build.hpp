#pragma once
/// Case data -> FE line models (coral::lines), and the moored bodies of a case: the bodies that
/// carry line ends with their lines as one network (lines between a body and a fixed point or
/// between two bodies), their statics data from the frequency model, and the steady environmental
/// loads of a sea state (wind, current drag on members, mean wave drift; freq/mean_loads.hpp).
#include <memory>
#include <string>
#include <vector>

#include "common/frequency_model.hpp"
#include "coral/io/case_model.hpp"
#include "coral/lines/line_model.hpp"
#include "coral/lines/moored_equilibrium.hpp"

namespace coral::app {

/// Builds the FE model of case line `index`; `sea_state` (empty: none) selects the current.
/// A body end is placed at the body's rest position + point.
lines::LineModel build_line_model(const io::Case& c, size_t index, const std::string& sea_state);

/// Steady environmental loads on one body [N, N m], inertial axes, about its reference point.
struct MeanLoads {
  Vec6 wind = Vec6::Zero();
  Vec6 current = Vec6::Zero();       ///< drag on the body's Morison members (the lines carry their own)
  Vec6 drift = Vec6::Zero();         ///< mean wave drift (WAMIT bodies with second-order data)
  std::string drift_source;          ///< "" when none
  Vec6 total() const { return wind + current + drift; }
};

/// Mean loads of sea state `sea_state` (empty: none) on case body `body`.
MeanLoads mean_environmental_loads(const io::Case& c, const FrequencyModel& fm, size_t body,
                                   const std::string& sea_state);

/// The bodies carrying line ends and their line network.
struct MooredModel {
  std::vector<int> bodies;                       ///< case body index per moored body
  std::vector<lines::MooredBodyModel> models;    ///< per moored body
  std::vector<double> mass, displaced_volume;    ///< [kg], [m^3] per moored body
  std::vector<std::string> notes;                ///< per moored body ("" or a modelling note)
  std::vector<MeanLoads> mean_loads;             ///< per moored body (zero without a sea state)
  std::vector<size_t> case_lines;                ///< case line index per network line
  std::unique_ptr<lines::MooringNetwork> network;
  /// Slot of case body k among the moored bodies, or -1.
  int slot(int case_body) const;
  /// 6M steady load: the mean environmental loads.
  VecX environmental_load() const;
};

/// Moored model of a case (frequency model `fm` of the same case). `sea_state`: current on the lines
/// and mean loads on the bodies (empty: calm); `remove_line`: a line left out (damaged condition;
/// InputError when no line has that name). Bodies with no line end are not part of it.
MooredModel build_moored_model(const io::Case& c, const FrequencyModel& fm, const std::string& sea_state,
                               const std::string& remove_line);

}  // namespace coral::app
