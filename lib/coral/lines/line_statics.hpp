#pragma once
/// Static equilibrium of one FE slender-rod line (Yang 2009 §2.5.5, eq. 2.139–2.148):
/// Newton's method on the assembled, banded system R(y) = 0 with the consistent
/// tangent, backtracking line search, load stepping on current drag and point loads,
/// and an elastic-catenary start shape with seabed contact.
#include <Eigen/Sparse>
#include <string>
#include <vector>

#include "coral/lines/line_element.hpp"
#include "coral/lines/line_model.hpp"

namespace coral::lines {

/// Index into `k.valuePtr()` of every entry (i, j) of every element block (15 x 15 at offset 8e),
/// element-major: slots[e * 225 + i * 15 + j]. `k` must be compressed and hold the blocks' pattern.
std::vector<int> element_value_slots(const Eigen::SparseMatrix<double>& k, int elements);


struct StaticOptions {
  StretchLaw stretch = StretchLaw::kHookean;
  double tolerance = 1e-9;       ///< scaled max-norm of the residual (forces / force scale)
  int max_iterations = 60;       ///< Newton iterations per load step
  int max_load_steps = 200;      ///< total load steps (after halvings) before giving up
  double ei_floor_ratio = 1e-8;  ///< numerical EI_min = ratio · EA · L_e² (only where EI is smaller)
};

/// Convergence record of a static solve.
struct StaticReport {
  bool converged = false;
  int iterations = 0;            ///< Newton iterations, all load steps
  int load_steps = 0;            ///< 1 when the full load converged directly
  double residual = 0.0;         ///< final scaled residual max-norm
  std::string start;             ///< "catenary", "catenary-touchdown", "straight", "given"
  std::vector<double> history;   ///< scaled residual norm at each iteration of the last step
};

/// Force at a line end (on the support: anchor, body or fixed point).
struct EndForce {
  Vec3 force = Vec3::Zero();     ///< [N] force the line exerts on its support
  double tension = 0.0;          ///< [N] |force| (effective tension)
  double horizontal = 0.0;       ///< [N] horizontal component magnitude
  double vertical = 0.0;         ///< [N] force.z (upward positive: anchor uplift > 0, fairlead pull-down < 0)
  double angle_deg = 0.0;        ///< atan2(vertical, horizontal) [deg], the line's angle at the end
};

/// A point along the solved line.
struct LineSample {
  double s = 0.0;                ///< [m] unstretched arc length from end A
  Vec3 r = Vec3::Zero();         ///< [m]
  double tension = 0.0;          ///< [N] effective tension λ + EI κ²
  double wall_tension = 0.0;     ///< [N] T_wall = T_eff + p_i A_i − p_e A_e
  double penetration = 0.0;      ///< [m] into the seabed (≤ 0: free)
};

struct StaticSolution {
  VecX y;                        ///< unknowns (layout of LineModel)
  StaticReport report;
  EndForce end_a, end_b;
  double laid_length = 0.0;      ///< [m] unstretched length carried by the seabed (see laid_length())
  double min_tension = 0.0;      ///< [N] effective
  double min_tension_s = 0.0;    ///< [m] where
};

/// The assembled static system of a line (residual, sparse tangent, boundary conditions).
/// Allocation-free in evaluate() once constructed. Later: dynamics adds mass terms.
class StaticSystem {
 public:
  StaticSystem(const LineModel& model, const StaticOptions& options);
  /// Residual R(y) (and tangent K when non-null) at load factor α; constrained rows are
  /// replaced by identity rows with zero residual. Reactions of the unconstrained
  /// residual at the end nodes are kept (reaction_a/b()).
  void evaluate(const VecX& y, double load_factor, VecX& R, Eigen::SparseMatrix<double>* K);
  /// Writes the prescribed end values into y.
  void apply_constraints(VecX& y) const;
  /// Sets the reference shape for seabed friction (defaults to the start shape).
  void set_reference(const VecX& y_ref) { y_ref_ = y_ref; }
  /// Residual scale of each unknown (force, force·length, length·force/EA).
  const VecX& scale() const { return scale_; }
  double scaled_norm(const VecX& R) const;
  const std::vector<bool>& constrained() const { return constrained_; }
  /// R of the end nodes' position rows before the constraint was applied [N].
  Vec3 reaction_a() const { return reaction_a_; }
  Vec3 reaction_b() const { return reaction_b_; }
  Eigen::SparseMatrix<double>& pattern() { return K_; }

 private:
  const LineModel& m_;
  StaticOptions opt_;
  std::vector<bool> constrained_;
  std::vector<int> fixed_index_;
  VecX fixed_value_, scale_, y_ref_;
  Eigen::SparseMatrix<double> K_;   ///< pattern holder
  std::vector<int> slot_;           ///< element e entry (i, j) -> index into K.valuePtr()
  Vec3 reaction_a_ = Vec3::Zero(), reaction_b_ = Vec3::Zero();
  std::vector<double> ei_floor_;
};

/// Elastic catenary start shape between the ends (seabed contact when the lower end
/// is on the seabed); straight line when the catenary does not apply. `kind` says which.
VecX catenary_start(const LineModel& model, StretchLaw law, std::string* kind = nullptr);

/// Checks that the line can reach its ends: chord ≤ L + Σ L_i T_max/EA_i with T_max
/// the smallest MBL (or 0.1 EA when no MBL is given). Throws InputError naming the line.
void check_reachable(const LineModel& model);

/// Solves the static equilibrium; throws NumericalError naming the line when Newton
/// fails after load stepping.
StaticSolution solve_statics(const LineModel& model, const StaticOptions& options = {}, const VecX* start = nullptr);

/// Effective tension at arc length s [N] (λ + EI κ²).
double tension_at(const LineModel& model, const VecX& y, double s, StretchLaw law = StretchLaw::kHookean);
/// Position at arc length s [m].
Vec3 position_at(const LineModel& model, const VecX& y, double s);
/// Samples `per_element` + 1 points per element (shared nodes once).
std::vector<LineSample> sample_line(const LineModel& model, const VecX& y, int per_element = 4,
                                    StretchLaw law = StretchLaw::kHookean);
/// Unstretched length carried by the seabed: ∫ k·penetration / w̃ ds [m] (element quadrature).
double laid_length(const LineModel& model, const VecX& y, int per_element = 32);

}  // namespace coral::lines
