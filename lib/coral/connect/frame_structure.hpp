#pragma once
/// Beam structures from 3-D frame elements (frame_element.hpp): members between nodes, each split
/// into equal elements with internal nodes, supports, nodal masses; assembly of K and the
/// consistent M, natural frequencies (generalised symmetric eigenproblem K φ = ω² M φ, Eigen),
/// static solutions, element end forces and stresses. BeamConnector turns one member into a
/// two-node Connector (internal nodes statically condensed).
#include <array>
#include <string>
#include <vector>

#include "coral/connect/frame_element.hpp"

namespace coral::connect {

class FrameStructure {
 public:
  struct Element {
    int n1, n2;          ///< node indices
    int member;          ///< owning member
    FrameSection section;
    double length;
    Mat3 axes;           ///< λ
  };
  /// Adds a node at a position [m]; returns its index.
  int add_node(const Vec3& position);
  /// Adds a member between two existing nodes split into `elements` elements; roll β [rad].
  /// Returns the member index.
  int add_member(int a, int b, const FrameSection& s, double roll, int elements);
  /// Fixes DOFs of a node (u, v, w, θx, θy, θz in global axes).
  void fix(int node, std::array<bool, 6> dofs = {true, true, true, true, true, true});
  /// Adds a lumped translational mass [kg] at a node.
  void add_mass(int node, double mass);

  int nodes() const { return static_cast<int>(positions_.size()); }
  int dofs() const { return 6 * nodes(); }
  const std::vector<Element>& elements() const { return elements_; }
  /// Internal and end nodes of a member in order from its first to its last node.
  const std::vector<int>& member_nodes(int member) const { return member_nodes_[member]; }

  /// Global stiffness and consistent mass (all DOFs, supports not applied).
  MatX stiffness() const;
  MatX mass() const;
  /// Lowest n natural frequencies [rad/s] with the supports applied (and mode shapes, all DOFs).
  std::vector<double> natural_frequencies(int n, MatX* modes = nullptr) const;
  /// Static displacements under nodal loads F (size dofs()) with the supports applied.
  VecX solve_static(const VecX& loads) const;
  /// End forces/stresses of every element for a displacement vector.
  std::vector<FrameEndForces> end_forces(const VecX& u) const;

 private:
  std::vector<int> free_dofs() const;
  std::vector<Vec3> positions_;
  std::vector<std::array<bool, 6>> fixed_;
  std::vector<double> masses_;
  std::vector<Element> elements_;
  std::vector<std::vector<int>> member_nodes_;
};

/// One frame member between two nodes as a Connector (`type: beam`): linear in the end motions
/// from the rest configuration, u = (p_A − p_A0, θ_A, p_B − p_B0, θ_B) with θ the rotation vector
/// of R R₀ᵀ; loads −K_c u with K_c the member stiffness condensed to its end nodes (Guyan). The
/// tangent is the exact derivative of this law (∂θ/∂δθ = J⁻¹(θ)). The condensed mass (12x12, for
/// the simulator to add to the end nodes) is available through condensed_mass().
class BeamConnector final : public Connector {
 public:
  BeamConnector(std::string name, const NodeState& rest_a, const NodeState& rest_b, const FrameSection& s,
                double roll, int elements, double damping_ratio_stiffness = 0.0);
  const std::string& name() const override { return name_; }
  void evaluate(double t, const NodeState& a, const NodeState& b, ConnectorLoad& load) const override;
  bool commit(double t, const NodeState& a, const NodeState& b) override;
  std::vector<ConnectorChannel> channels() const override;
  void channel_values(double* out) const override;
  const Mat12& condensed_stiffness() const { return Kc_; }
  const Mat12& condensed_mass() const { return Mc_; }

 private:
  Vec12 displacement(const NodeState& a, const NodeState& b, Mat3* Ja, Mat3* Jb) const;
  std::string name_;
  NodeState rest_a_, rest_b_;
  FrameSection section_;
  double length_;
  Mat3 axes_;
  Mat12 Kc_, Mc_;
  double beta_;  // stiffness-proportional damping C = β K_c [s]
  double last_[14] = {};
};

}  // namespace coral::connect
