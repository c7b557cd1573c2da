#pragma once
/// Lines attached to rigid bodies: for the body poses (reference point X, orientation R,
/// body -> inertial) every line is solved with its body ends at x = X + R p, and the
/// line loads on the bodies and the 6N x 6N mooring stiffness follow from the lines'
/// consistent tangents by static condensation. A line may join a body to a fixed point
/// (anchor, fixed point) or two bodies (end_a on body A, end_b on body B, or both on one body).
///
/// Condensation (per line, body ends c, all other unknowns f, fixed ends' rows constrained):
///   S = K_cc − K_cf K_ff⁻¹ K_fc        [N/m], 3m x 3m for m ends on bodies,
/// so the forces of the line on its supports F_c = −R_c change by δF = −S δx.
/// Rigid-body map with spatial small rotation increments δθ about the current pose
/// (R' = exp([δθ]×) R), attachment offset r = R p (inertial axes):
///   δx_c = J_c δq_b(c), J = [I, −[r]×];  load on body b: L_b = Σ_{c on b} [F_c; r_c × F_c];
///   K_bd = −∂L_b/∂q_d = Σ_{c on b, e on d} J_cᵀ S_ce J_e − δ_bd Σ_{c on b} [0 0; 0 [F_c]×[r_c]×]
/// (the last term: geometric moment of the end force). K is in general non-symmetric
/// (follower-type moment term); it is the exact Jacobian of the loads with respect to the pose
/// increments used by the body Newton iteration (moored_equilibrium.hpp).
///
/// Line solves start from the previous shape of the line moved with its ends; when that fails
/// (a taut line, a jump between branches) from the elastic catenary, and then by continuation
/// of the end positions from the last converged ones in 2, 4, ... 64 sub-steps.
#include <string>
#include <vector>

#include "coral/core/types.hpp"
#include "coral/lines/line_statics.hpp"

namespace coral::lines {

/// Pose of a rigid body: reference point and orientation (body -> inertial).
struct BodyPose {
  Vec3 position = Vec3::Zero();       ///< [m] inertial
  Mat3 rotation = Mat3::Identity();
  /// Pose after spatial increments dq = (dX, dθ): X + dX, exp([dθ]×) R.
  BodyPose moved(const Vec6& dq) const;
};

/// Where a line end is held: on body `body` (>= 0) at `point` (body frame, relative to the
/// reference point), or (body < 0) at the position of the line model's end (anchor, fixed point).
struct EndAttachment {
  int body = -1;
  Vec3 point = Vec3::Zero();          ///< [m] body frame
  bool on_body() const { return body >= 0; }
};

/// One line of a network of bodies.
struct NetworkLine {
  LineModel model;                    ///< built (the body ends' positions are overwritten at each pose)
  EndAttachment end[2];               ///< end_a, end_b
};

/// One line solved at the body poses.
struct NetworkLineState {
  StaticSolution solution;
  Vec3 position[2] = {Vec3::Zero(), Vec3::Zero()};  ///< [m] inertial positions of end_a, end_b
  Vec3 force[2] = {Vec3::Zero(), Vec3::Zero()};     ///< [N] force of the line on the support of end_a, end_b
  std::vector<int> body_ends;         ///< ends (0: a, 1: b) on bodies, order of the blocks of end_stiffness
  MatX end_stiffness;                 ///< [N/m] S = −∂F/∂x of the body ends (3m x 3m)
  int restarts = 0;                   ///< 0: warm start; 1: catenary start; k > 1: 2^(k−1) end sub-steps
};

/// The lines at the body poses: loads and stiffness about the bodies' reference points (inertial axes).
struct NetworkState {
  VecX load;                          ///< [N, N m] 6N: force and moment of all lines on each body
  MatX stiffness;                     ///< 6N x 6N, K = −∂load/∂q (N/m, N/rad, N m/m, N m/rad)
  std::vector<NetworkLineState> lines;
};

/// Condensed stiffness S = K_cc − K_cf K_ff⁻¹ K_fc [N/m] of the line ends `ends` (0: a, 1: b; each
/// pinned) at the solved unknowns y: a 3m x 3m matrix, blocks in the order of `ends`.
/// `y_ref`: seabed-friction reference (nullptr: y itself).
MatX condensed_ends_stiffness(const LineModel& model, const VecX& y, const std::vector<int>& ends,
                              const StaticOptions& options = {}, const VecX* y_ref = nullptr);
/// The 3x3 case of one end.
Mat3 condensed_end_stiffness(const LineModel& model, const VecX& y, int end, const StaticOptions& options = {},
                             const VecX* y_ref = nullptr);

/// Lines between N bodies and fixed points. Keeps the last solution of each line as the next start.
class MooringNetwork {
 public:
  MooringNetwork(std::vector<NetworkLine> lines, int bodies, StaticOptions options = {});
  size_t size() const { return lines_.size(); }
  int body_count() const { return bodies_; }
  const NetworkLine& line(size_t i) const { return lines_[i]; }
  /// Solves every line at `poses` (one per body); with `stiffness` false only the loads are computed.
  NetworkState evaluate(const std::vector<BodyPose>& poses, bool stiffness = true);
  /// Makes the line shapes of `state` the start of the next solves (after a rejected trial pose:
  /// the FE lines can hold more than one branch, so a start far from the pose may pick another).
  void set_start(const NetworkState& state);
  /// Central finite-difference stiffness −∂load/∂q with steps h_x [m] and h_θ [rad] (check of evaluate()).
  MatX finite_difference_stiffness(const std::vector<BodyPose>& poses, double h_x = 1e-3, double h_theta = 1e-5);
  /// Inertial position of end `end` of line i at the poses.
  Vec3 end_position(size_t i, int end, const std::vector<BodyPose>& poses) const;

 private:
  std::vector<NetworkLine> lines_;
  int bodies_ = 0;
  StaticOptions opt_;
  std::vector<VecX> last_;            ///< last converged unknowns per line (warm start)
  NetworkLineState solve_line(size_t i, const std::vector<BodyPose>& poses, bool stiffness);
};

// ---- one body (the interface of the single-body moored statics, kept for its users) ----

/// One line with one end (pinned) on the body; its other end is fixed (anchor, fixed point).
struct BodyLine {
  LineModel model;                    ///< built (the body end's position is overwritten at each pose)
  int body_end = 1;                   ///< 0: end_a is on the body, 1: end_b
  Vec3 point = Vec3::Zero();          ///< [m] attachment point, body frame, relative to the reference point
};

/// One line solved at a pose.
struct LineAtPose {
  StaticSolution solution;
  Vec3 attachment = Vec3::Zero();     ///< [m] inertial position of the body end
  Vec3 force = Vec3::Zero();          ///< [N] force of the line on the body
  Mat3 end_stiffness = Mat3::Zero();  ///< [N/m] S = −∂F/∂x (condensed consistent tangent)
};

/// Lines at a pose: load and stiffness about the body reference point (inertial axes).
struct MooringState {
  Vec6 load = Vec6::Zero();           ///< [N, N m] force and moment of all lines on the body
  Mat6 stiffness = Mat6::Zero();      ///< [N/m, N/rad, N m/m, N m/rad] K = −∂load/∂q
  std::vector<LineAtPose> lines;
};

/// The lines of one body (a MooringNetwork of one body).
class MooringSystem {
 public:
  explicit MooringSystem(std::vector<BodyLine> lines, StaticOptions options = {});
  size_t size() const { return lines_.size(); }
  const BodyLine& line(size_t i) const { return lines_[i]; }
  MooringState evaluate(const BodyPose& pose, bool stiffness = true);
  void set_start(const MooringState& state);
  Mat6 finite_difference_stiffness(const BodyPose& pose, double h_x = 1e-3, double h_theta = 1e-5);

 private:
  std::vector<BodyLine> lines_;
  MooringNetwork net_;
  static std::vector<NetworkLine> to_network(const std::vector<BodyLine>& lines);
};

}  // namespace coral::lines
