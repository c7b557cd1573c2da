#include "coral/sim/line_coupling.hpp"

#include <cmath>
#include <cstdio>

#include "coral/core/error.hpp"
#include "coral/lines/mooring_system.hpp"

namespace coral::sim {

void RampedWaveField::kinematics(const Vec3& p, double t, Vec3& u, Vec3& dudt) const {
  inner_->kinematics(p, t, u, dudt);
  if (ramp_ > 0.0 && t < ramp_) {
    const double r = t <= 0.0 ? 0.0 : 0.5 * (1.0 - std::cos(kPi * t / ramp_));
    u *= r;
    dudt *= r;
  }
}

LineCoupling::LineCoupling(lines::LineModel model, Attachment end_a, Attachment end_b,
                           const lines::DynamicOptions& dynamic, const lines::StaticOptions& statics, double t0,
                           std::vector<double> tension_at, const VecX* y_start)
    : model_(std::move(model)), dopt_(dynamic), sopt_(statics), tension_at_(std::move(tension_at)), t0_(t0) {
  att_[0] = end_a;
  att_[1] = end_b;
  for (int e = 0; e < 2; ++e)
    if (att_[e].body >= 0) ends_.push_back(e);
  if (y_start) {
    y_static_ = *y_start;
  } else {
    y_static_ = lines::solve_statics(model_, sopt_).y;
  }
  line_ = std::make_unique<lines::LineDynamics>(model_, y_static_, dopt_, t0_);
  refresh_committed_forces();
}

void LineCoupling::set_wave_field(std::shared_ptr<const lines::WaveField> waves) {
  waves_ = std::move(waves);
  line_->set_wave_field(waves_.get());
}

void LineCoupling::refresh_committed_forces() {
  for (size_t k = 0; k < ends_.size(); ++k) {
    force_[k] = (ends_[k] == 0 ? line_->end_a() : line_->end_b()).force;
    for (size_t j = 0; j < ends_.size(); ++j) tangent_[k][j].setZero();
  }
}

void LineCoupling::trial(double t, std::span<const Vec3> x, bool statics) {
  (void)t;
  using End = lines::LineDynamics::End;
  if (statics) {
    lines::LineModel& m = model_;
    for (size_t k = 0; k < ends_.size(); ++k) (ends_[k] == 0 ? m.end_a : m.end_b).position = x[k];
    const lines::StaticSolution s = lines::solve_statics(m, sopt_, &y_static_);
    y_trial_static_ = s.y;
    for (size_t k = 0; k < ends_.size(); ++k) {
      force_[k] = (ends_[k] == 0 ? s.end_a : s.end_b).force;
      for (size_t j = 0; j < ends_.size(); ++j) tangent_[k][j].setZero();
      tangent_[k][k] = lines::condensed_end_stiffness(m, s.y, ends_[k], sopt_);
    }
    return;
  }
  for (size_t k = 0; k < ends_.size(); ++k) line_->set_end_target(ends_[k] == 0 ? End::kA : End::kB, x[k]);
  line_->trial();
  for (size_t k = 0; k < ends_.size(); ++k) {
    const End ek = ends_[k] == 0 ? End::kA : End::kB;
    force_[k] = line_->trial_end_force(ek);
    for (size_t j = 0; j < ends_.size(); ++j) tangent_[k][j] = line_->end_stiffness(ek, ends_[j] == 0 ? End::kA : End::kB);
  }
}

void LineCoupling::commit(bool statics) {
  if (statics) {
    if (y_trial_static_.size() == y_static_.size()) y_static_ = y_trial_static_;
    line_ = std::make_unique<lines::LineDynamics>(model_, y_static_, dopt_, t0_);
    if (waves_) line_->set_wave_field(waves_.get());
    refresh_committed_forces();
    return;
  }
  line_->commit();
}

void LineCoupling::save_state(std::vector<double>& out) const {
  // The committed line unknowns; LineDynamics offers no setter for velocity and acceleration yet,
  // so a restart re-creates the line at this shape (see restore_state).
  out.push_back(line_->time());
  out.push_back(static_cast<double>(line_->y().size()));
  out.insert(out.end(), line_->y().data(), line_->y().data() + line_->y().size());
  out.insert(out.end(), line_->velocity().data(), line_->velocity().data() + line_->velocity().size());
  out.insert(out.end(), line_->acceleration().data(), line_->acceleration().data() + line_->acceleration().size());
}

void LineCoupling::restore_state(std::span<const double>& in) {
  if (in.size() < 2) throw ConfigError("checkpoint: line '" + model_.name + "' state missing");
  const double t = in[0];
  const size_t n = static_cast<size_t>(in[1]);
  if (n != static_cast<size_t>(model_.unknown_count()) || in.size() < 2 + 3 * n)
    throw ConfigError("checkpoint: line '" + model_.name + "' does not match the case");
  VecX y = Eigen::Map<const VecX>(in.data() + 2, static_cast<Eigen::Index>(n));
  // the driven ends' positions of the model must be those of the committed shape
  model_.end_a.position = y.segment<3>(lines::LineModel::r_index(0));
  model_.end_b.position = y.segment<3>(lines::LineModel::r_index(model_.element_count()));
  line_ = std::make_unique<lines::LineDynamics>(model_, y, dopt_, t);
  if (waves_) line_->set_wave_field(waves_.get());
  refresh_committed_forces();
  in = in.subspan(2 + 3 * n);
}

std::vector<Channel> LineCoupling::channels() const {
  std::vector<Channel> c{{model_.name + ".tension_a", "N"}, {model_.name + ".tension_b", "N"}};
  for (double f : tension_at_) {
    char buf[48];
    std::snprintf(buf, sizeof buf, ".tension_at_%g", f);
    c.push_back({model_.name + buf, "N"});
  }
  return c;
}

void LineCoupling::channel_values(double* out) const {
  out[0] = line_->end_a().tension;
  out[1] = line_->end_b().tension;
  const double len = model_.total_length();
  for (size_t i = 0; i < tension_at_.size(); ++i)
    out[2 + i] = lines::tension_at(model_, line_->y(), tension_at_[i] * len, dopt_.stretch);
}

}  // namespace coral::sim
