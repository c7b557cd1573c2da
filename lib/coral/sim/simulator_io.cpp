/// Output channels and checkpoints of sim::Simulator.
#include <cstdint>
#include <cstring>
#include <fstream>

#include "coral/core/error.hpp"
#include "coral/core/log.hpp"
#include "coral/core/rotation.hpp"
#include "coral/sim/simulator.hpp"
#include "coral/sim/simulator_internal.hpp"

namespace coral::sim {

void Simulator::build_channels() {
  channels_.clear();
  static const char* xyz[3] = {"x", "y", "z"};
  for (const RigidBody& b : bodies_) {
    for (int k = 0; k < 6; ++k) channels_.push_back({b.name + "." + dof_name(k), k < 3 ? "m" : "deg"});
    for (int k = 0; k < 3; ++k) channels_.push_back({b.name + ".cog." + xyz[k], "m"});
  }
  for (const OutputPoint& p : points_) {
    for (int k = 0; k < 3; ++k) channels_.push_back({p.name + "." + xyz[k], "m"});
    for (int k = 0; k < 3; ++k) channels_.push_back({p.name + ".v" + xyz[k], "m/s"});
    for (int k = 0; k < 3; ++k) channels_.push_back({p.name + ".a" + xyz[k], "m/s^2"});
  }
  for (const auto& c : couplings_)
    for (const Channel& ch : c->channels()) channels_.push_back(ch);
  for (const auto& c : connectors_)
    for (const connect::ConnectorChannel& ch : c->connector->channels()) channels_.push_back({ch.name, ch.unit});
}

void Simulator::channel_values(double* out) const {
  size_t k = 0;
  for (size_t i = 0; i < bodies_.size(); ++i) {
    const BodyState& s = state_[i];
    const RigidBody& b = bodies_[i];
    for (int j = 0; j < 3; ++j) out[k++] = s.position[j] - b.rest_position[j];
    const Vec3 e = euler_from_rotation(s.rotation * b.rest_rotation.transpose()) * kRadToDeg;
    for (int j = 0; j < 3; ++j) out[k++] = e[j];
    const Vec3 g = s.point(b.cog) - (b.rest_position + b.rest_rotation * b.cog);
    for (int j = 0; j < 3; ++j) out[k++] = g[j];
  }
  for (const OutputPoint& p : points_) {
    const BodyState& s = state_[static_cast<size_t>(p.body)];
    const RigidBody& b = bodies_[static_cast<size_t>(p.body)];
    const Vec3 r = s.rotation * p.point;
    const Vec3 x = s.position + r - (b.rest_position + b.rest_rotation * p.point);
    const Vec3 v = s.velocity + s.angular_velocity.cross(r);
    const Vec3 a = s.acceleration + s.angular_acceleration.cross(r) + s.angular_velocity.cross(s.angular_velocity.cross(r));
    for (int j = 0; j < 3; ++j) out[k++] = x[j];
    for (int j = 0; j < 3; ++j) out[k++] = v[j];
    for (int j = 0; j < 3; ++j) out[k++] = a[j];
  }
  for (const auto& c : couplings_) {
    c->channel_values(out + k);
    k += c->channels().size();
  }
  for (const auto& c : connectors_) {
    c->connector->channel_values(out + k);
    k += c->connector->channels().size();
  }
}

namespace {

constexpr char kMagic[8] = {'C', 'O', 'R', 'A', 'L', 'S', 'I', 'M'};
/// 2: complete line-dynamics state (factorised tangent, λ history, targets; lines::LineDynamics::save_state)
constexpr std::uint32_t kVersion = 2;

void put(std::vector<double>& v, const Vec3& x) { v.insert(v.end(), x.data(), x.data() + 3); }
void put(std::vector<double>& v, const Vec6& x) { v.insert(v.end(), x.data(), x.data() + 6); }
void put(std::vector<double>& v, const Mat3& x) { v.insert(v.end(), x.data(), x.data() + 9); }
template <class T>
void get(std::span<const double>& in, T& x) {
  const size_t n = static_cast<size_t>(x.size());
  if (in.size() < n) throw ConfigError("checkpoint: truncated body data");
  std::memcpy(x.data(), in.data(), n * sizeof(double));
  in = in.subspan(n);
}

}  // namespace

void Simulator::save_checkpoint(const std::filesystem::path& path) const {
  std::vector<std::vector<double>> blocks;
  std::vector<double> head{t_, static_cast<double>(steps_), opt_.dt, static_cast<double>(bodies_.size()),
                           static_cast<double>(loads_.size()), static_cast<double>(couplings_.size()),
                           static_cast<double>(connectors_.size()), static_cast<double>(total_iterations_)};
  blocks.push_back(head);
  std::vector<double> b;
  for (const BodyData& d : data_) {
    put(b, d.xg), put(b, d.vg), put(b, d.ag), put(b, d.R), put(b, d.w), put(b, d.alpha), put(b, d.h), put(b, d.G);
  }
  blocks.push_back(b);
  for (const auto& l : loads_) {
    blocks.emplace_back();
    l->save_state(blocks.back());
  }
  for (const auto& c : couplings_) {
    blocks.emplace_back();
    c->save_state(blocks.back());
  }
  blocks.emplace_back();  // the committed internal states of the body-point connectors (friction regimes, channels)
  for (const auto& cl : connectors_) cl->connector->save_state(blocks.back());
  const std::filesystem::path tmp = path.string() + ".tmp";
  {
    std::ofstream f(tmp, std::ios::binary | std::ios::trunc);
    if (!f) throw std::runtime_error("cannot write checkpoint " + tmp.string());
    f.write(kMagic, 8);
    f.write(reinterpret_cast<const char*>(&kVersion), sizeof kVersion);
    const std::uint64_t nb = blocks.size();
    f.write(reinterpret_cast<const char*>(&nb), sizeof nb);
    for (const auto& blk : blocks) {
      const std::uint64_t n = blk.size();
      f.write(reinterpret_cast<const char*>(&n), sizeof n);
      f.write(reinterpret_cast<const char*>(blk.data()), static_cast<std::streamsize>(n * sizeof(double)));
    }
    if (!f) throw std::runtime_error("cannot write checkpoint " + tmp.string());
  }
  std::filesystem::rename(tmp, path);
}

void Simulator::load_checkpoint(const std::filesystem::path& path) {
  std::ifstream f(path, std::ios::binary);
  if (!f) throw InputError({path.string(), 0, "--restart"}, "cannot open checkpoint");
  char magic[8];
  std::uint32_t version = 0;
  std::uint64_t nb = 0;
  f.read(magic, 8);
  f.read(reinterpret_cast<char*>(&version), sizeof version);
  f.read(reinterpret_cast<char*>(&nb), sizeof nb);
  if (!f || std::memcmp(magic, kMagic, 8) != 0 || version != kVersion)
    throw InputError({path.string(), 0, "--restart"}, "not a coral-sim checkpoint of version " + std::to_string(kVersion) +
                                                             " (written by another coral-sim version?)");
  std::vector<std::vector<double>> blocks(nb);
  for (auto& blk : blocks) {
    std::uint64_t n = 0;
    f.read(reinterpret_cast<char*>(&n), sizeof n);
    if (!f || n > (std::uint64_t{1} << 34)) throw InputError({path.string(), 0, "--restart"}, "truncated checkpoint");
    blk.resize(n);
    f.read(reinterpret_cast<char*>(blk.data()), static_cast<std::streamsize>(n * sizeof(double)));
    if (!f) throw InputError({path.string(), 0, "--restart"}, "truncated checkpoint");
  }
  const size_t expect = 2 + loads_.size() + couplings_.size();
  if ((blocks.size() != expect && blocks.size() != expect + 1) || blocks[0].size() != 8 || blocks[0][2] != opt_.dt ||
      blocks[0][3] != static_cast<double>(bodies_.size()) || blocks[0][4] != static_cast<double>(loads_.size()) ||
      blocks[0][5] != static_cast<double>(couplings_.size()) || blocks[0][6] != static_cast<double>(connectors_.size()))
    throw InputError({path.string(), 0, "--restart"},
                     "the checkpoint does not match this case (bodies, loads, lines, connectors or dt differ)");
  t_ = blocks[0][0];
  steps_ = static_cast<long>(blocks[0][1]);
  total_iterations_ = static_cast<long>(blocks[0][7]);
  std::span<const double> in(blocks[1]);
  for (BodyData& d : data_) {
    get(in, d.xg), get(in, d.vg), get(in, d.ag), get(in, d.R), get(in, d.w), get(in, d.alpha), get(in, d.h), get(in, d.G);
  }
  for (size_t i = 0; i < loads_.size(); ++i) {
    std::span<const double> s(blocks[2 + i]);
    loads_[i]->restore_state(s);
  }
  for (size_t i = 0; i < couplings_.size(); ++i) {
    std::span<const double> s(blocks[2 + loads_.size() + i]);
    couplings_[i]->restore_state(s);
  }
  // reference-point states from the CoG data
  for (size_t i = 0; i < data_.size(); ++i) {
    BodyData& d = data_[i];
    const RigidBody& b = bodies_[i];
    reference_point_state(b, d.R, d.xg, d.vg, d.ag, d.w, d.alpha, state_[i]);
  }
  if (blocks.size() == expect + 1) {  // connector states present: restored as committed, no re-commit
    std::span<const double> s(blocks[expect]);
    for (const auto& cl : connectors_) cl->connector->restore_state(s);
    initialised_ = true;
    return;
  }
  if (!connectors_.empty())
    log::warning("checkpoint: connector internal states (friction anchors, contact flags) are not in the checkpoint; "
                 "the restart re-commits them at the restored pose, so a run with stick-slip or contact may differ "
                 "from the uninterrupted one");
  for (const auto& cl : connectors_) {  // as initialise(): evaluate, then commit at the restored pose
    cl->connector->evaluate(t_, node_state(cl->a, state_), node_state(cl->b, state_), cl->load);
    cl->connector->commit(t_, node_state(cl->a, state_), node_state(cl->b, state_));
  }
  initialised_ = true;
}

}  // namespace coral::sim
