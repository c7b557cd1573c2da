#include "coral/sim/load_radiation.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "coral/core/error.hpp"

namespace coral::sim {

namespace {
void gather(const SystemState& state, const std::vector<int>& dofs, VecX& v) {
  for (size_t k = 0; k < dofs.size(); ++k) {
    const int d = dofs[k];
    const BodyState& b = state.bodies[static_cast<size_t>(d / 6)];
    const int c = d % 6;
    v[static_cast<Eigen::Index>(k)] = c < 3 ? b.velocity[c] : b.angular_velocity[c - 3];
  }
}
void add_added_mass(const SystemState& state, const std::vector<int>& dofs, const MatX& a_inf,
                    Eigen::Ref<VecX> force, LoadJacobian* jac) {
  const auto n = static_cast<Eigen::Index>(dofs.size());
  for (Eigen::Index j = 0; j < n; ++j) {
    const int d = dofs[static_cast<size_t>(j)];
    const BodyState& b = state.bodies[static_cast<size_t>(d / 6)];
    const int c = d % 6;
    const double acc = c < 3 ? b.acceleration[c] : b.angular_acceleration[c - 3];
    for (Eigen::Index i = 0; i < n; ++i) {
      const double a = a_inf(i, j);
      if (a == 0.0) continue;
      force[dofs[static_cast<size_t>(i)]] -= a * acc;
      if (jac) jac->mass(dofs[static_cast<size_t>(i)], d) += a;
    }
  }
}
void put(std::vector<double>& out, const VecX& v) { out.insert(out.end(), v.data(), v.data() + v.size()); }
void put(std::vector<double>& out, const MatX& m) { out.insert(out.end(), m.data(), m.data() + m.size()); }
void take(std::span<const double>& in, double* dst, size_t n, const std::string& who) {
  if (in.size() < n) throw ConfigError("checkpoint: truncated state of load '" + who + "'");
  std::copy(in.begin(), in.begin() + static_cast<std::ptrdiff_t>(n), dst);
  in = in.subspan(n);
}
}  // namespace

RadiationLoad::RadiationLoad(std::string name, RadiationKernels kernels, bool added_mass)
    : name_(std::move(name)), kernels_(std::move(kernels)), added_mass_(added_mass) {
  n_ = static_cast<int>(kernels_.dofs.size());
  if (!(kernels_.dt > 0)) throw std::invalid_argument("RadiationLoad: kernel step must be > 0");
  capacity_ = kernels_.samples();
  for (const auto& p : kernels_.pairs) {
    if (p.k.size() != capacity_) throw std::invalid_argument("RadiationLoad: kernels of different lengths");
    k0_.push_back(p.k.front());
  }
  history_ = MatX::Zero(n_, static_cast<Eigen::Index>(capacity_));
  next_history_ = VecX::Zero(n_);
  last_memory_ = VecX::Zero(n_);
  v_ = VecX::Zero(n_);
}

double RadiationLoad::kernel_at(const RadiationKernels::Pair& p, double t) const {
  const double x = t / kernels_.dt;
  const auto m = static_cast<size_t>(std::floor(x));
  if (m + 1 >= p.k.size()) return m + 1 == p.k.size() && x - static_cast<double>(m) < 1e-9 ? p.k.back() : 0.0;
  const double w = x - static_cast<double>(m);
  return (1.0 - w) * p.k[m] + w * p.k[m + 1];
}

void RadiationLoad::velocities(const SystemState& state, VecX& v) const { gather(state, kernels_.dofs, v); }

void RadiationLoad::add(const SystemState& state, Eigen::Ref<VecX> force, LoadJacobian* jac) const {
  if (added_mass_) add_added_mass(state, kernels_.dofs, kernels_.a_inf, force, jac);
  if (kernels_.pairs.empty()) return;
  velocities(state, v_);
  const double dt = kernels_.dt;
  const double h = committed_ ? state.time - t_commit_ : 0.0;
  if (!committed_ || h <= 1e-12 * dt) {
    // at (or before) the last committed time: μ from the history with the trial velocity as newest sample
    if (!committed_) return;  // μ(0) = 0
    for (size_t p = 0; p < kernels_.pairs.size(); ++p) {
      const auto& kp = kernels_.pairs[p];
      double mu = 0.0;
      for (size_t m = 0; m < count_; ++m) {
        const size_t col = (head_ + capacity_ - m) % capacity_;
        const double vj = m == 0 ? v_[kp.j] : history_(kp.j, static_cast<Eigen::Index>(col));
        const double w = (m == 0 || m + 1 == count_) ? 0.5 * dt : dt;
        mu += w * kp.k[m] * vj;
      }
      if (count_ == 1) mu = 0.0;
      force[kernels_.dofs[static_cast<size_t>(kp.i)]] -= mu;
    }
    return;
  }
  if (std::abs(h - dt) <= 1e-9 * dt) {
    for (size_t p = 0; p < kernels_.pairs.size(); ++p) {
      const auto& kp = kernels_.pairs[p];
      const double mu = 0.5 * dt * k0_[p] * v_[kp.j];
      force[kernels_.dofs[static_cast<size_t>(kp.i)]] -= mu;
      if (jac) jac->damping(kernels_.dofs[static_cast<size_t>(kp.i)], kernels_.dofs[static_cast<size_t>(kp.j)]) += 0.5 * dt * k0_[p];
    }
    for (int i = 0; i < n_; ++i) force[kernels_.dofs[static_cast<size_t>(i)]] -= next_history_[i];
    return;
  }
  // general h: history samples at t_c - m dt, kernel at h + m dt (linear interpolation)
  const double tk = dt * static_cast<double>(capacity_ - 1);
  for (size_t p = 0; p < kernels_.pairs.size(); ++p) {
    const auto& kp = kernels_.pairs[p];
    double mu = 0.5 * h * (k0_[p] * v_[kp.j]);
    for (size_t m = 0; m < count_; ++m) {
      const double lag = h + dt * static_cast<double>(m);
      if (lag > tk) break;
      const size_t col = (head_ + capacity_ - m) % capacity_;
      const bool last = m + 1 == count_ || lag + dt > tk;
      double w = m == 0 ? 0.5 * h + (last ? 0.0 : 0.5 * dt) : (last ? 0.5 * dt : dt);
      mu += w * kernel_at(kp, lag) * history_(kp.j, static_cast<Eigen::Index>(col));
    }
    force[kernels_.dofs[static_cast<size_t>(kp.i)]] -= mu;
    if (jac) jac->damping(kernels_.dofs[static_cast<size_t>(kp.i)], kernels_.dofs[static_cast<size_t>(kp.j)]) += 0.5 * h * k0_[p];
  }
}

void RadiationLoad::commit(const SystemState& state) {
  velocities(state, v_);
  const double dt = kernels_.dt;
  if (committed_ && std::abs(state.time - t_commit_) <= 1e-9 * dt) {
    history_.col(static_cast<Eigen::Index>(head_)) = v_;  // same time again: replace
  } else {
    if (committed_ && std::abs(state.time - t_commit_ - dt) > 1e-6 * dt)
      throw NumericalError("radiation load '" + name_ + "': committed step " + std::to_string(state.time - t_commit_) +
                           " s differs from the kernel step " + std::to_string(dt) + " s (t = " +
                           std::to_string(state.time) + " s)");
    head_ = committed_ ? (head_ + 1) % capacity_ : 0;
    history_.col(static_cast<Eigen::Index>(head_)) = v_;
    if (count_ < capacity_) ++count_;
    committed_ = true;
  }
  t_commit_ = state.time;
  // history part of μ(t_c + dt): samples m = 0..count-1 at lag (m + 1) dt, trapezoid weights
  next_history_.setZero();
  last_memory_.setZero();
  const size_t terms = std::min(count_, capacity_ - 1);  // lags up to L dt
  for (const auto& kp : kernels_.pairs) {
    double mu = 0.0, mu_now = 0.0;
    for (size_t m = 0; m < terms; ++m) {
      const size_t col = (head_ + capacity_ - m) % capacity_;
      const double vj = history_(kp.j, static_cast<Eigen::Index>(col));
      // the oldest sample: τ = 0 (m = count - 1) or τ = t - T_K (m = L - 1)
      const double w = (m + 1 == terms) ? 0.5 * dt : dt;
      mu += w * kp.k[m + 1] * vj;
    }
    for (size_t m = 0; m < count_; ++m) {
      const size_t col = (head_ + capacity_ - m) % capacity_;
      const double w = (m == 0 || m + 1 == count_) ? 0.5 * dt : dt;
      mu_now += w * kp.k[m] * history_(kp.j, static_cast<Eigen::Index>(col));
    }
    if (count_ == 1) mu_now = 0.0;
    next_history_[kp.i] += mu;
    last_memory_[kp.i] += mu_now;
  }
}

void RadiationLoad::save_state(std::vector<double>& out) const {
  out.push_back(static_cast<double>(head_));
  out.push_back(static_cast<double>(count_));
  out.push_back(t_commit_);
  out.push_back(committed_ ? 1.0 : 0.0);
  put(out, history_);
  put(out, next_history_);
  put(out, last_memory_);
}

void RadiationLoad::restore_state(std::span<const double>& in) {
  double h[4];
  take(in, h, 4, name_);
  head_ = static_cast<size_t>(h[0]);
  count_ = static_cast<size_t>(h[1]);
  t_commit_ = h[2];
  committed_ = h[3] != 0.0;
  if (head_ >= capacity_ || count_ > capacity_) throw ConfigError("checkpoint: bad ring buffer of load '" + name_ + "'");
  take(in, history_.data(), static_cast<size_t>(history_.size()), name_);
  take(in, next_history_.data(), static_cast<size_t>(next_history_.size()), name_);
  take(in, last_memory_.data(), static_cast<size_t>(last_memory_.size()), name_);
}

RadiationStateSpaceLoad::RadiationStateSpaceLoad(std::string name, std::vector<int> dofs, MatX a_inf,
                                                 const hydro::StateSpaceModel& m, double dt, bool added_mass)
    : name_(std::move(name)), dofs_(std::move(dofs)), a_inf_(std::move(a_inf)), added_mass_(added_mass), dt_(dt) {
  const auto ns = static_cast<Eigen::Index>(m.states());
  const auto n = static_cast<Eigen::Index>(dofs_.size());
  if (static_cast<Eigen::Index>(m.ndof()) != n) throw std::invalid_argument("RadiationStateSpaceLoad: DOF count differs");
  const MatX id = MatX::Identity(ns, ns);
  Eigen::PartialPivLU<MatX> lu(id - 0.5 * dt * m.a);
  p_ = lu.solve(id + 0.5 * dt * m.a);
  q_ = lu.solve(0.5 * dt * m.b);
  c_ = m.c;
  cq_ = c_ * q_;
  cp_ = c_ * p_;
  z_ = VecX::Zero(ns);
  zs_ = VecX::Zero(ns);
  v_c_ = VecX::Zero(n);
  mu_c_ = VecX::Zero(n);
  mu_next_base_ = VecX::Zero(n);
  v_ = VecX::Zero(n);
  mu_ = VecX::Zero(n);
}

void RadiationStateSpaceLoad::add(const SystemState& state, Eigen::Ref<VecX> force, LoadJacobian* jac) const {
  if (added_mass_) add_added_mass(state, dofs_, a_inf_, force, jac);
  if (!committed_) return;
  gather(state, dofs_, v_);
  const double h = state.time - t_commit_;
  double s = h / dt_;
  if (std::abs(s - 1.0) < 1e-9) s = 1.0;
  if (s <= 0.0) s = 0.0;
  mu_.noalias() = cq_ * v_;
  mu_ += mu_next_base_;
  mu_ = (1.0 - s) * mu_c_ + s * mu_;
  for (size_t i = 0; i < dofs_.size(); ++i) force[dofs_[i]] -= mu_[static_cast<Eigen::Index>(i)];
  if (jac)
    for (size_t i = 0; i < dofs_.size(); ++i)
      for (size_t j = 0; j < dofs_.size(); ++j)
        jac->damping(dofs_[i], dofs_[j]) += s * cq_(static_cast<Eigen::Index>(i), static_cast<Eigen::Index>(j));
}

void RadiationStateSpaceLoad::commit(const SystemState& state) {
  gather(state, dofs_, v_);
  if (committed_ && std::abs(state.time - t_commit_) > 1e-9 * dt_) {
    if (std::abs(state.time - t_commit_ - dt_) > 1e-6 * dt_)
      throw NumericalError("radiation state-space load '" + name_ + "': committed step " +
                           std::to_string(state.time - t_commit_) + " s differs from the model step " +
                           std::to_string(dt_) + " s (t = " + std::to_string(state.time) + " s)");
    // z_{n+1} = P z_n + Q (v_n + v_{n+1})
    v_c_ += v_;
    zs_.noalias() = p_ * z_;
    zs_.noalias() += q_ * v_c_;
    z_.swap(zs_);
  }
  committed_ = true;
  t_commit_ = state.time;
  v_c_ = v_;
  mu_c_.noalias() = c_ * z_;
  mu_next_base_.noalias() = cp_ * z_;
  mu_next_base_.noalias() += cq_ * v_c_;
}

void RadiationStateSpaceLoad::save_state(std::vector<double>& out) const {
  out.push_back(t_commit_);
  out.push_back(committed_ ? 1.0 : 0.0);
  put(out, z_);
  put(out, v_c_);
  put(out, mu_c_);
  put(out, mu_next_base_);
}

void RadiationStateSpaceLoad::restore_state(std::span<const double>& in) {
  double h[2];
  take(in, h, 2, name_);
  t_commit_ = h[0];
  committed_ = h[1] != 0.0;
  for (VecX* v : {&z_, &v_c_, &mu_c_, &mu_next_base_}) take(in, v->data(), static_cast<size_t>(v->size()), name_);
}

}  // namespace coral::sim
