#pragma once
/// Lines attached to one rigid body: for a body pose (reference point X, orientation R,
/// body -> inertial) every line is solved with its body end at x = X + R p, and the
/// total line load on the body and the 6x6 mooring stiffness follow from the lines'
/// consistent tangents by static condensation.
///
/// Condensation (per line, body end c, all other unknowns f, anchor rows fixed):
///   S = K_cc − K_cf K_ff⁻¹ K_fc        [N/m], the end's 3x3 secant-free tangent,
/// so the force of the line on the body F = −R_c changes by δF = −S δx.
/// Rigid-body map with spatial small rotation increments δθ about the current pose
/// (R' = exp([δθ]×) R), attachment offset r = R p (inertial axes):
///   δx = J δq, J = [I, −[r]×];  load L = Σ [F; r × F];
///   K = −∂L/∂q = Σ ( Jᵀ S J − [0 0; 0 [F]×[r]×] )            (geometric moment term)
/// K is in general non-symmetric (follower-type moment term); it is the exact Jacobian
/// of the load with respect to the pose increments used by the body Newton iteration.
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

/// Condensed 3x3 stiffness S = K_cc − K_cf K_ff⁻¹ K_fc [N/m] of line end `end` (0: a, 1: b)
/// at the solved unknowns y (the end must be pinned; the other end stays as in the model).
/// `y_ref`: seabed-friction reference (nullptr: y itself).
Mat3 condensed_end_stiffness(const LineModel& model, const VecX& y, int end, const StaticOptions& options = {},
                             const VecX* y_ref = nullptr);

/// The lines of one body. Keeps the last solution of each line as the next start.
class MooringSystem {
 public:
  explicit MooringSystem(std::vector<BodyLine> lines, StaticOptions options = {});
  size_t size() const { return lines_.size(); }
  const BodyLine& line(size_t i) const { return lines_[i]; }
  /// Solves every line at `pose`; with `stiffness` false only the load is computed.
  MooringState evaluate(const BodyPose& pose, bool stiffness = true);
  /// Makes the line shapes of `state` the start of the next solves (after a rejected trial pose:
  /// the FE lines can hold more than one branch, so a start far from the pose may pick another).
  void set_start(const MooringState& state);
  /// Central finite-difference stiffness −∂load/∂q with steps h_x [m] and h_θ [rad] (check of evaluate()).
  Mat6 finite_difference_stiffness(const BodyPose& pose, double h_x = 1e-3, double h_theta = 1e-5);

 private:
  std::vector<BodyLine> lines_;
  StaticOptions opt_;
  std::vector<VecX> last_;            ///< last converged unknowns per line (warm start)
  LineAtPose solve_line(size_t i, const BodyPose& pose, bool stiffness);
};

}  // namespace coral::lines
