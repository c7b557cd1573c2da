#include "coral/sim/line_coupling.hpp"

#include <cmath>
#include <cstdio>

#include "coral/core/error.hpp"
#include "coral/lines/mooring_system.hpp"
#include "coral/lines/state_archive.hpp"
#include "coral/sim/load_common.hpp"

namespace coral::sim {

namespace {
constexpr double kCouplingStateTag = 4.2e7 + 2;  ///< marks a LineCoupling block (format 2)
}  // namespace

void RampedWaveField::kinematics(const Vec3& p, double t, Vec3& u, Vec3& dudt) const {
  inner_->kinematics(p, t, u, dudt);
  if (ramp_ > 0.0 && t < ramp_) {
    const double r = load_ramp(t, ramp_);
    u *= r;
    dudt *= r;
  }
}

void RampedWaveField::kinematics_batch(std::span<const Vec3> p, double t, std::span<Vec3> u, std::span<Vec3> dudt,
                                       lines::WaveCache* cache) const {
  inner_->kinematics_batch(p, t, u, dudt, cache);
  if (ramp_ > 0.0 && t < ramp_) {
    const double r = load_ramp(t, ramp_);
    for (size_t i = 0; i < p.size(); ++i) {
      u[i] *= r;
      dudt[i] *= r;
    }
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
  anchor_ground_ends();
  refresh_committed_forces();
}

void LineCoupling::anchor_ground_ends() {
  using End = lines::LineDynamics::End;
  for (int e = 0; e < 2; ++e) {
    const End end = e == 0 ? End::kA : End::kB;
    if (att_[e].body < 0 && line_->driven(end)) line_->set_end_anchored(end);  // never retargeted here
  }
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
    anchor_ground_ends();
    if (waves_) line_->set_wave_field(waves_.get());
    refresh_committed_forces();
    return;
  }
  line_->commit();
}

void LineCoupling::save_state(std::vector<double>& out) const {
  // The coupling's own state (the static shape and the model's end positions of the last static
  // solve: warm start and reference of a later static solve; the last forces and tangents), then the
  // line's complete dynamic state (lines::LineDynamics::save_state, bit-exact restart).
  out.push_back(kCouplingStateTag);
  lines::StateArchive ar = lines::StateArchive::writer(out);
  LineCoupling& self = const_cast<LineCoupling&>(*this);  // the writer only reads
  ar(self.y_static_), ar(self.model_.end_a.position), ar(self.model_.end_b.position), ar(self.force_), ar(self.tangent_);
  line_->save_state(out);
}

void LineCoupling::restore_state(std::span<const double>& in) {
  if (in.empty() || in[0] != kCouplingStateTag)
    throw ConfigError("checkpoint: line '" + model_.name + "': no line state (a checkpoint of an older coral-sim?)");
  in = in.subspan(1);
  // In place: the line object built for this case (attachment nodes, wave field) is kept and its
  // state overwritten; the model's end positions only matter for statics.
  lines::StateArchive ar = lines::StateArchive::reader(in, "line '" + model_.name + "'");
  ar(y_static_), ar(model_.end_a.position), ar(model_.end_b.position), ar(force_), ar(tangent_);
  if (y_static_.size() != model_.unknown_count())
    throw ConfigError("checkpoint: line '" + model_.name + "' does not match the case (unknowns differ)");
  in = in.subspan(ar.consumed());
  line_->restore_state(in);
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
