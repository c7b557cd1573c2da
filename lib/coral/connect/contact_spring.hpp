#pragma once
/// Contact spring / fender between two nodes (`type: fender`), THEORY-NOTES §5 [2.81–2.82]: no
/// force while the gap is open, a linear or tabulated force–deflection law once it closes, optional
/// damping (in contact only) and regularised Coulomb friction in the tangential plane.
///
/// Frame S = R_A R_s with local z along the contact normal n (node A's frame, pointing from A
/// towards B: B moving along +n opens the gap). u = Sᵀ(p_B − p_A) − u₀ (zero at rest).
///   deflection δ = −u_z − g₀ (g₀ initial gap [m] ≥ 0)
///   normal force N = max(0, F(δ) − c u̇_z) for δ > 0, else 0   (F(δ) = k δ, or the table)
///   friction     f_t = −μ N v_t / √(|v_t|² + ε²),   v_t = (u̇_x, u̇_y)
/// Force on B in S axes: (f_t, N); the opposite force acts on A along the same line of action.
#include <string>
#include <vector>

#include "coral/connect/relative_frame.hpp"

namespace coral::connect {

struct ContactLaw {
  double gap = 0.0;                  ///< g₀ [m] initial gap (≥ 0)
  double stiffness = 0.0;            ///< k [N/m] linear law (used when the table is empty)
  std::vector<double> deflection;    ///< table [m], ascending, first 0
  std::vector<double> force;         ///< table [N], F(0) = 0; beyond the last point the last slope
  double damping = 0.0;              ///< c [N s/m], only in contact
  double friction = 0.0;             ///< μ [-] tangential
  double friction_width = 1e-3;      ///< ε [m/s]
  /// F(δ) and dF/dδ for δ ≥ 0.
  double curve(double delta, double* slope) const;
};

class ContactSpring final : public Connector {
 public:
  /// normal: contact normal in node A's frame (pointing towards B).
  ContactSpring(std::string name, ContactLaw law, const Vec3& normal);
  void set_rest(const NodeState& a, const NodeState& b) override { frame_.set_rest(a, b); }
  const std::string& name() const override { return name_; }
  void evaluate(double t, const NodeState& a, const NodeState& b, ConnectorLoad& load) const override;
  bool commit(double t, const NodeState& a, const NodeState& b) override;
  std::vector<ConnectorChannel> channels() const override;
  void channel_values(double* out) const override;
  const ContactLaw& law() const { return law_; }

 private:
  /// Local load and Jacobians; returns the normal force.
  double local(const RelativeState& s, Vec6& g, Mat6& K, Mat6& C) const;
  std::string name_;
  ContactLaw law_;
  RelativeFrame frame_;
  double last_[4] = {0, 0, 0, 0};  // deflection, normal force, friction force magnitude, contact flag
};

/// Orientation whose third column is the unit vector n (the other two complete a right-handed set).
Mat3 frame_from_axis(const Vec3& n);

}  // namespace coral::connect
