#pragma once
/// The linear frequency-domain model of N rigid bodies (6N DOFs, body by body):
///   [-omega^2 (M + A(omega)) + i omega (B(omega) + B_lin + B_drag) + K] X = F(omega, beta) + F_drag,
/// x(t) = Re{X e^{i omega t}} per unit wave amplitude (DESIGN.md conventions). A, B and F come from
/// WAMIT databases (possibly shared by several bodies of one multi-body run, with their coupling
/// terms) and from Morison members; K holds the hydrostatics (weight term counted once), member
/// buoyancy and the bodies' extra linear stiffness (e.g. an equivalent mooring).
#include <memory>
#include <string>
#include <vector>

#include "coral/core/types.hpp"
#include "coral/hydro/hydro_database.hpp"
#include "coral/hydro/morison_member.hpp"

namespace coral::freq {

/// Everything of one body that does not come from a WAMIT database.
struct BodyModel {
  std::string name;
  Vec3 position = Vec3::Zero();   ///< reference point at rest, inertial [m]
  Mat3 rotation = Mat3::Identity();
  Mat6 mass = Mat6::Zero();       ///< about the reference point, inertial axes
  Vec3 cog = Vec3::Zero();        ///< CoG relative to the reference point, inertial axes [m]
  Mat6 stiffness = Mat6::Zero();  ///< weight term, member hydrostatics, linear_stiffness (WAMIT C is added by the group)
  Mat6 damping = Mat6::Zero();    ///< linear_damping
  Mat6 quadratic_damping = Mat6::Zero();
  std::shared_ptr<const hydro::MorisonBody> members;  ///< may be null
};

/// Bodies that take their radiation/diffraction data from one WAMIT database.
struct WamitGroup {
  std::shared_ptr<const hydro::HydroDatabase> db;
  std::vector<int> bodies;     ///< system body indices
  std::vector<int> db_bodies;  ///< matching 0-based body index inside the database
  Vec3 origin = Vec3::Zero();  ///< where the WAMIT global origin sits in the inertial frame [m]
  double yaw = 0.0;            ///< yaw of the WAMIT axes in the inertial frame [rad]
};

class FrequencySystem {
 public:
  FrequencySystem(std::vector<BodyModel> bodies, std::vector<WamitGroup> groups, const hydro::Water& water);

  size_t nbody() const { return bodies_.size(); }
  size_t ndof() const { return 6 * bodies_.size(); }
  const std::vector<BodyModel>& bodies() const { return bodies_; }
  const std::vector<WamitGroup>& groups() const { return groups_; }
  const hydro::Water& water() const { return water_; }

  const MatX& mass() const { return mass_; }
  const MatX& stiffness() const { return stiffness_; }       ///< total restoring matrix
  const MatX& linear_damping() const { return damping_; }
  /// Added mass and radiation damping at omega (WAMIT interpolated + Morison added mass).
  void radiation(double omega, MatX& added_mass, MatX& damping) const;
  /// Wave excitation per unit amplitude at omega for heading beta [rad] (WAMIT + Morison inertia).
  void excitation(double omega, double beta, CVecX& force) const;
  /// Frequency range covered by the WAMIT databases (0..inf when none).
  std::pair<double, double> wamit_range() const;
  bool has_drag() const;

 private:
  std::vector<BodyModel> bodies_;
  std::vector<WamitGroup> groups_;
  hydro::Water water_;
  MatX mass_, stiffness_, damping_;
  MatX member_added_mass_;
  std::vector<Eigen::MatrixXd> group_transform_;  ///< block-diagonal rotation per group (WAMIT -> inertial)
};

}  // namespace coral::freq

namespace coral::freq {
/// Gravity (weight) contribution to the restoring matrix about the reference point for a body of
/// `mass` [kg] with CoG at `cog` (relative to the reference point, inertial axes) [m]:
/// C44 = C55 = -m g z_G, C46 = m g x_G, C56 = m g y_G (WAMIT manual, hydrostatics section).
Mat6 weight_stiffness(double mass, const Vec3& cog, double g);
}  // namespace coral::freq
