#pragma once
/// Hydro-pneumatic riser tensioner between a hull point (node A) and the riser top (node B),
/// THEORY-NOTES §6 and Yang (2009) §2.6 [2.196–2.199] (`type: tensioner`).
///
/// Frame S = R_A R_s, local z along the hull's tensioner axis. Stroke z = u_z + z_i (riser top minus
/// hull along the axis, up-stroke positive; z_i the stroke at the rest geometry), ż = u̇_z.
/// Axial force on the riser top (all `count` units together, each carrying 1/count of it):
///   nonlinear: T'(z) = T₀ (1 + z/z₀)^(−n)                          [2.196]
///              F_f   = −μ T'(z) s(ż), s = ż/√(ż² + ε²) (ε > 0)      [2.197], or −μ T' σ with σ the
///                      sign of ż at the last commit (ε = 0: exact sign, lagged one step)
///              F_s   = −k (z − z_up)^p for z > z_up, +k (z_down − z)^p for z < z_down, p = 1 or 3
///   linear:    T₀ − k_L z − c_L ż,  k_L = n T₀/z₀ by default, no stroke limits  [2.198]
/// Lateral guidance (the tension ring in its guides): −k_lat u_xy − c_lat u̇_xy.
/// The surface-tree weight W acts on the riser top downwards (inertial −z): riser tension T' − W
/// [2.199]; the hull feels only −T'. T₀ includes W.
#include <string>

#include "coral/connect/relative_frame.hpp"

namespace coral::connect {

struct TensionerParams {
  enum class Model { kNonlinear, kLinear };
  enum class Stopper { kLinear, kCubic };
  Model model = Model::kNonlinear;
  double nominal_tension = 0.0;      ///< T₀ [N] of the riser (tree weight included), > 0
  double accumulator_length = 0.0;   ///< z₀ [m] > 0
  double gas_exponent = 1.1;         ///< n [-]
  int count = 1;                     ///< units per riser
  double tree_weight = 0.0;          ///< W [N] ≥ 0
  double friction = 0.0;             ///< μ [-]
  double friction_width = 0.01;      ///< ε [m/s]; 0: exact sign lagged one step
  double stroke_down = -1e30, stroke_up = 1e30;  ///< [m], stroke_down < 0 < stroke_up
  Stopper stopper = Stopper::kCubic;
  double stopper_stiffness = 1.46e11;///< [N/m] (linear) or [N/m³] (cubic)
  double linear_stiffness = 0.0;     ///< k_L [N/m]; 0: n T₀ / z₀
  double linear_damping = 0.0;       ///< c_L [N s/m]
  double lateral_stiffness = 1e8;    ///< [N/m]
  double lateral_damping = 0.0;      ///< [N s/m]
  double initial_stroke = 0.0;       ///< z_i [m]
};

class Tensioner final : public Connector {
 public:
  /// axis: tensioner axis in node A's frame (up-stroke direction).
  Tensioner(std::string name, const TensionerParams& p, const Vec3& axis);
  void set_rest(const NodeState& a, const NodeState& b) override { frame_.set_rest(a, b); }
  const std::string& name() const override { return name_; }
  void evaluate(double t, const NodeState& a, const NodeState& b, ConnectorLoad& load) const override;
  bool commit(double t, const NodeState& a, const NodeState& b) override;
  void save_state(std::vector<double>& out) const override;
  void restore_state(std::span<const double>& in) override;
  std::vector<ConnectorChannel> channels() const override;
  void channel_values(double* out) const override;
  const TensionerParams& params() const { return p_; }

  /// Axial force on the riser top and its derivatives w.r.t. stroke and stroke rate (tree weight excluded).
  struct Axial {
    double tension = 0.0, friction = 0.0, stopper = 0.0;  ///< [N]
    double total = 0.0, dz = 0.0, dzdot = 0.0;             ///< [N], [N/m], [N s/m]
  };
  Axial axial(double t, double z, double zdot) const;

 private:
  std::string name_;
  TensionerParams p_;
  RelativeFrame frame_;
  double sigma_ = 0.0;  // sign of ż at the last commit (lagged exact friction)
  double last_[8] = {};
};

}  // namespace coral::connect
