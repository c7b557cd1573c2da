#pragma once
/// Results of a coral-rao run shared by its CSV, JSON and plot writers.
#include <string>
#include <vector>

#include "common/frequency_model.hpp"
#include "coral/freq/drag_linearisation.hpp"
#include "coral/freq/spectral_response.hpp"

namespace coral::app {

/// RAOs of one linearisation ("none" = without drag): x[h] is ndof x n_omega per heading.
struct RaoSet {
  std::string sea_state;
  std::vector<CMatX> x;
};

/// Linearisation and spectral response of one sea state.
struct SeaResult {
  std::string name;
  bool regular = false;
  bool has_drag = false;
  const SeaState* sea = nullptr;
  freq::DragLinearisation drag;
  std::vector<freq::ChannelResponse> response;  ///< per channel
};

}  // namespace coral::app
