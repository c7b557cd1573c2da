#pragma once
/// Linear spectral response of every channel in a sea state:
///   S_r(omega) = sum_d w_d(omega) S(omega) |H_r(omega, beta_d)|^2,
/// moments, standard deviation, significant value and most probable maximum
/// (post::response_statistics); a regular wave gives the response amplitude |H_r| H/2.
#include <vector>

#include "coral/freq/drag_linearisation.hpp"
#include "coral/freq/response_channels.hpp"
#include "coral/post/response_statistics.hpp"

namespace coral::freq {

struct ChannelResponse {
  post::ResponseStatistics stats;  ///< irregular seas
  double amplitude = 0.0;          ///< regular wave: response amplitude [unit]
  std::vector<double> spectrum;    ///< S_r on the sea's integration grid [unit^2 s/rad]
};

/// Response of all channels for `sea` with the given linearisation (may be null: no drag).
std::vector<ChannelResponse> spectral_response(const FrequencySystem& sys, const SeaInput& sea,
                                               const DragLinearisation* drag,
                                               const std::vector<ResponseChannel>& channels,
                                               double duration = post::kDefaultStormDuration);

}  // namespace coral::freq
