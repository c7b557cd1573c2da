#include "coral/freq/spectral_response.hpp"

#include "coral/freq/response_solver.hpp"

namespace coral::freq {

std::vector<ChannelResponse> spectral_response(const FrequencySystem& sys, const SeaInput& sea,
                                               const DragLinearisation* drag,
                                               const std::vector<ResponseChannel>& channels, double duration) {
  ResponseSolver solver(sys, sea.omega, sea.beta);
  std::vector<CMatX> x;
  solver.solve(drag, x);
  std::vector<ChannelResponse> out(channels.size());
  const size_t nw = sea.omega.size();
  for (size_t c = 0; c < channels.size(); ++c) {
    ChannelResponse& r = out[c];
    if (sea.regular) {
      r.amplitude = std::abs(channels[c].value(x[0].col(0), sea.omega[0])) * sea.amplitude;
      continue;
    }
    r.spectrum.assign(nw, 0.0);
    for (size_t j = 0; j < sea.beta.size(); ++j)
      for (size_t k = 0; k < nw; ++k)
        r.spectrum[k] += sea.beta_weight[j][k] * sea.density[k] *
                         std::norm(channels[c].value(x[j].col(static_cast<Eigen::Index>(k)), sea.omega[k]));
    r.stats = post::response_statistics(sea.omega, r.spectrum, duration);
  }
  return out;
}

}  // namespace coral::freq
