#include "coral/sim/load_wave.hpp"

#include <cmath>
#include <stdexcept>

#include "coral/env/wave_synthesis.hpp"
#include "coral/sim/load_common.hpp"

namespace coral::sim {

double ForceSeries::at(size_t column, double t) const {
  const auto n = static_cast<size_t>(values.rows());
  const auto c = static_cast<Eigen::Index>(column);
  if (n == 0) return 0.0;
  double x = t / dt;
  if (periodic) {
    x = std::fmod(x, static_cast<double>(n));
    if (x < 0) x += static_cast<double>(n);
    const auto k = static_cast<size_t>(x);
    const double w = x - static_cast<double>(k);
    const size_t k0 = k % n, k1 = (k + 1) % n;
    return (1.0 - w) * values(static_cast<Eigen::Index>(k0), c) + w * values(static_cast<Eigen::Index>(k1), c);
  }
  if (x <= 0) return values(0, c);
  if (x >= static_cast<double>(n - 1)) return values(static_cast<Eigen::Index>(n - 1), c);
  const auto k = static_cast<size_t>(x);
  const double w = x - static_cast<double>(k);
  return (1.0 - w) * values(static_cast<Eigen::Index>(k), c) + w * values(static_cast<Eigen::Index>(k + 1), c);
}

WaveExcitationLoad::WaveExcitationLoad(std::string name, const env::WaveComponents& components, const CMatX& coefficient,
                                       Mode mode, double ramp, double dt, double duration)
    : name_(std::move(name)), mode_(mode), ramp_(ramp), omega_(components.omega) {
  if (static_cast<size_t>(coefficient.cols()) != components.size())
    throw std::invalid_argument("WaveExcitationLoad: one coefficient column per wave component expected");
  for (Eigen::Index d = 0; d < coefficient.rows(); ++d)
    if (coefficient.row(d).cwiseAbs().maxCoeff() > 0) dofs_.push_back(static_cast<int>(d));
  coef_.resize(static_cast<Eigen::Index>(dofs_.size()), coefficient.cols());
  value_.setZero(static_cast<Eigen::Index>(dofs_.size()));
  for (size_t k = 0; k < dofs_.size(); ++k) coef_.row(static_cast<Eigen::Index>(k)) = coefficient.row(dofs_[k]);
  if (mode_ == Mode::kPrecomputed && !components.empty()) {
    if (!(dt > 0) || !(duration > 0)) throw std::invalid_argument("WaveExcitationLoad: dt and duration must be > 0");
    const double nd = components.duration / dt;
    const bool on_grid = components.record_length && std::abs(nd - std::round(nd)) < 1e-9 * nd &&
                         std::abs(components.duration - duration) <= 1e-9 * duration;
    const size_t samples = on_grid ? 0 : static_cast<size_t>(std::ceil(duration / dt)) + 2;
    env::WaveSynthesis syn(components, dt, samples);
    fft_ = syn.uses_fft();
    series_.dt = dt;
    series_.periodic = fft_;
    series_.dofs = dofs_;
    series_.values.resize(static_cast<Eigen::Index>(syn.samples()), static_cast<Eigen::Index>(dofs_.size()));
    std::vector<Complex> c(components.size());
    std::vector<double> out(syn.samples());
    for (size_t k = 0; k < dofs_.size(); ++k) {
      for (size_t n = 0; n < c.size(); ++n) c[n] = coef_(static_cast<Eigen::Index>(k), static_cast<Eigen::Index>(n));
      syn.synthesise(c, out);
      for (size_t j = 0; j < out.size(); ++j) series_.values(static_cast<Eigen::Index>(j), static_cast<Eigen::Index>(k)) = out[j];
    }
  }
}

void WaveExcitationLoad::values_at(double t, double r) const {
  if (mode_ == Mode::kPrecomputed) {
    for (size_t k = 0; k < dofs_.size(); ++k) value_[static_cast<Eigen::Index>(k)] = r * series_.at(k, t);
    return;
  }
  value_.setZero();
  for (size_t n = 0; n < omega_.size(); ++n) {
    const Complex e(r * std::cos(omega_[n] * t), r * std::sin(omega_[n] * t));
    for (size_t k = 0; k < dofs_.size(); ++k)
      value_[static_cast<Eigen::Index>(k)] += (coef_(static_cast<Eigen::Index>(k), static_cast<Eigen::Index>(n)) * e).real();
  }
}

void WaveExcitationLoad::force_at(double t, Eigen::Ref<VecX> force) const {
  values_at(t, 1.0);
  for (size_t k = 0; k < dofs_.size(); ++k) force[dofs_[k]] += value_[static_cast<Eigen::Index>(k)];
}

void WaveExcitationLoad::add(const SystemState& state, Eigen::Ref<VecX> force, LoadJacobian* jac) const {
  const double r = load_ramp(state.time, ramp_);
  if (r == 0.0 || dofs_.empty()) return;
  values_at(state.time, r);
  add_dof_forces(state, dofs_, value_, force, jac);
}

SecondOrderLoad::SecondOrderLoad(std::string name, const hydro::SecondOrderRecord& rec, std::vector<int> dofs,
                                 double ramp, bool periodic)
    : name_(std::move(name)), ramp_(ramp) {
  if (dofs.size() != rec.dofs.size()) throw std::invalid_argument("SecondOrderLoad: one system DOF per record DOF");
  if (rec.time.size() < 2) throw std::invalid_argument("SecondOrderLoad: record too short");
  series_.dt = rec.time[1] - rec.time[0];
  series_.periodic = periodic;
  series_.dofs = std::move(dofs);
  const auto n = static_cast<Eigen::Index>(rec.time.size());
  series_.values = MatX::Zero(n, static_cast<Eigen::Index>(rec.dofs.size()));
  for (size_t k = 0; k < rec.dofs.size(); ++k) {
    if (!rec.difference.empty()) series_.values.col(static_cast<Eigen::Index>(k)) += rec.difference[k];
    if (!rec.sum.empty()) series_.values.col(static_cast<Eigen::Index>(k)) += rec.sum[k];
  }
  value_.setZero(static_cast<Eigen::Index>(rec.dofs.size()));
}

void SecondOrderLoad::add(const SystemState& state, Eigen::Ref<VecX> force, LoadJacobian* jac) const {
  const double r = load_ramp(state.time, ramp_);
  if (r == 0.0) return;
  for (size_t k = 0; k < series_.dofs.size(); ++k) value_[static_cast<Eigen::Index>(k)] = r * series_.at(k, state.time);
  add_dof_forces(state, series_.dofs, value_, force, jac);
}

}  // namespace coral::sim
