#pragma once
/// Hydrodynamic database of a (multi-)body system in SI units: radiation A(w),
/// B(w), A(0), A(inf); excitation X(w, beta) per unit wave amplitude; hydrostatic
/// restoring C; rigid-body mass from the WAMIT .mmx; optional RAOs, mean drift
/// per method and full QTFs. Built from WAMIT numeric files (read_wamit) or
/// programmatically (set_*). Data are kept exactly as given (never symmetrised);
/// pairs or DOFs that the files omit are 0 (see the `present` masks).
///
/// Conventions: DOFs body by body (surge..yaw, 6N in all), omega [rad/s]
/// ascending, headings [deg] counter-clockwise from +x (direction of
/// propagation), harmonic convention x(t) = Re{X e^{i omega t}} (WAMIT).
///
/// Interpolation (documented in doc/drafts/wamit.md):
/// - omega: piecewise linear between grid points; a value within 1e-9 (relative
///   to the grid's largest value) of a grid point returns that point exactly.
///   Outside the grid the end value is returned and a warning is logged once per
///   quantity and database (coral::log::warning).
/// - heading: piecewise linear in degrees, complex values interpolated in real
///   and imaginary parts. The query is reduced modulo 360 onto the grid. When the
///   grid covers the full circle (the gap between the last heading and the first
///   + 360 is no larger than the largest step of the grid, e.g. -180..180 or
///   0..330 step 30) the interpolation wraps across 360. Otherwise (e.g. 0..180
///   only) a heading outside the grid throws coral::ConfigError: no symmetry is
///   assumed and nothing is extrapolated.
#include <array>
#include <atomic>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "coral/core/types.hpp"
#include "coral/hydro/wamit_scaling.hpp"
#include "coral/io/wamit_common.hpp"
#include "coral/io/wamit_mmx.hpp"
#include "coral/io/wamit_qtf.hpp"

namespace coral::hydro {

using io::QtfKind;

/// Mean-drift method of WAMIT: .7 control surface, .8 momentum (far field), .9 pressure.
enum class DriftMethod { kControlSurface, kMomentum, kPressure };
std::string to_string(DriftMethod m);  ///< "control_surface" | "momentum" | "pressure"
DriftMethod parse_drift_method(std::string_view text);  ///< also accepts "7", "8", "9"
std::string wamit_extension(DriftMethod m);             ///< "7" | "8" | "9"

/// Options of read_wamit / write_wamit: aggregate, so `{rho, g, ulen}` works.
struct WamitOptions {
  double rho = 1025.0;  ///< [kg/m^3]
  double g = 9.80665;   ///< [m/s^2]; should equal the gravity of the WAMIT run (.mmx)
  double ulen = 1.0;    ///< WAMIT ULEN [m]
  io::WamitFirstColumn first_column = io::WamitFirstColumn::kPeriod;  ///< IPEROUT 1 or 2
  size_t nbody = 0;     ///< 0: from .mmx NBODY, else from the largest index of the first file
  WamitScaling scaling() const { return {rho, g, ulen}; }
};

/// Complex per-DOF values on a (heading, omega) grid (excitation, RAO).
struct HeadingTable {
  std::vector<double> omega;          ///< ascending [rad/s]
  std::vector<double> headings_deg;   ///< ascending [deg]
  std::vector<std::vector<CVecX>> values;  ///< [heading][omega] -> 6N values (SI)
  io::MaskVecX present;               ///< DOFs that the source listed
  /// Bilinear interpolation (see the file comment for the rules).
  CVecX at(double omega, double heading_deg) const;
};

/// Mean drift force of one method, SI per unit amplitude squared [N/m^2, N m/m^2].
struct MeanDrift {
  DriftMethod method = DriftMethod::kPressure;
  std::vector<double> omega;                        ///< ascending [rad/s]
  std::vector<std::array<double, 2>> headings_deg;  ///< (beta1, beta2) [deg]
  std::vector<std::vector<CVecX>> force;            ///< [pair][omega] -> 6N
  std::vector<std::vector<CVecX>> alt;              ///< WAMIT rows with negative mode index (|I|), as given
  io::MaskVecX present, present_alt;
  /// Unidirectional drift (beta1 = beta2 = heading), interpolated like excitation.
  CVecX at(double omega, double heading_deg) const;
};

/// Full QTF, SI per unit amplitude squared; q[pair][dof](i, j) = Q(omega_i, omega_j).
struct Qtf {
  QtfKind kind = QtfKind::kDifference;
  std::vector<double> omega;
  std::vector<std::array<double, 2>> headings_deg;
  std::vector<std::vector<CMatX>> q;
  std::vector<io::MaskX> given;  ///< entries that were rows of the file (rest filled by symmetry)
  io::MaskVecX present;
  /// Index of the heading pair (exact to 1e-9 deg); throws ConfigError when absent.
  size_t heading_index(double beta1_deg, double beta2_deg) const;
};

/// Heading bracket: value = (1-w) v[i0] + w v[i1]. Throws ConfigError when the
/// grid does not cover the heading (see the file comment).
struct HeadingBracket {
  size_t i0 = 0, i1 = 0;
  double w = 0.0;
};
HeadingBracket bracket_heading(const std::vector<double>& grid_deg, double heading_deg);

class HydroDatabase {
 public:
  HydroDatabase() = default;

  /// Reads whichever of prefix.1/.2/.3/.4/.hst/.7/.8/.9/.12d/.12s/.mmx exist
  /// (InputError when none does) and dimensionalises them with rho, g, ulen.
  /// .3 (diffraction) gives the excitation; .2 (Haskind) is used when .3 is absent
  /// and is otherwise kept as haskind_table(). A gravity or length scale in the
  /// .mmx that differs from the options by > 1e-4 relative is logged as a warning.
  static HydroDatabase read_wamit(const std::string& prefix, const WamitOptions& options = {});
  /// Writes the held data back as non-dimensional WAMIT files prefix.<ext>.
  void write_wamit(const std::string& prefix, const WamitOptions& options = {},
                   const io::WamitWriteOptions& write_options = {}) const;

  size_t nbody() const { return ndof_ / 6; }
  size_t ndof() const { return ndof_; }

  // radiation
  bool has_radiation() const { return !omega_.empty(); }
  const std::vector<double>& omega() const { return omega_; }  ///< radiation grid [rad/s]
  MatX added_mass(double omega) const;  ///< [kg, kg m, kg m^2]
  MatX damping(double omega) const;     ///< [kg/s, kg m/s, kg m^2/s]
  const std::vector<MatX>& added_mass_table() const { return a_; }
  const std::vector<MatX>& damping_table() const { return b_; }
  const io::MaskX& radiation_present() const { return rad_present_; }
  bool has_a_infinite() const { return a_inf_.has_value(); }
  const MatX& a_infinite() const;
  bool has_a_zero() const { return a_zero_.has_value(); }
  const MatX& a_zero() const;

  // excitation (per unit wave amplitude, [N/m, N m/m])
  bool has_excitation() const { return excitation_.has_value(); }
  const std::vector<double>& headings_deg() const;  ///< excitation headings (empty if none)
  const std::vector<double>& excitation_omega() const;
  CVecX excitation(double omega, double heading_deg) const;
  const HeadingTable& excitation_table() const;
  bool has_haskind() const { return haskind_.has_value(); }
  const HeadingTable& haskind_table() const;
  bool has_rao() const { return rao_.has_value(); }
  CVecX rao(double omega, double heading_deg) const;  ///< [m/m, rad/m]
  const HeadingTable& rao_table() const;

  // statics and mass
  bool has_hydrostatics() const { return c_.has_value(); }
  const MatX& hydrostatics() const;  ///< [N/m, N, N m]
  bool has_mass() const { return mass_.has_value(); }
  const MatX& mass() const;  ///< rigid-body mass from .mmx (block diagonal) [kg, kg m, kg m^2]
  const std::optional<io::WamitMmx>& mmx() const { return mmx_; }  ///< raw listing (non-dimensional)

  // second order
  bool has_mean_drift(DriftMethod m) const { return drift_[static_cast<size_t>(m)].has_value(); }
  const MeanDrift& mean_drift(DriftMethod m) const;
  bool has_qtf(QtfKind k) const { return qtf_[static_cast<size_t>(k)].has_value(); }
  const Qtf& qtf(QtfKind k) const;

  const std::string& source() const { return source_; }  ///< prefix or description
  const std::vector<std::string>& files() const { return files_; }  ///< files read

  // programmatic construction (sizes checked: std::invalid_argument)
  void set_source(std::string s) { source_ = std::move(s); }
  void set_radiation(std::vector<double> omega, std::vector<MatX> a, std::vector<MatX> b);
  void set_a_zero(MatX a);
  void set_a_infinite(MatX a);
  void set_excitation(HeadingTable x);
  void set_haskind(HeadingTable x);
  void set_rao(HeadingTable x);
  void set_hydrostatics(MatX c);
  void set_mass(MatX m);
  void set_mmx(io::WamitMmx m) { mmx_ = std::move(m); }
  void set_mean_drift(MeanDrift d);
  void set_qtf(Qtf q);

 private:
  /// Warning flag that survives copies (copying resets nothing).
  struct Once {
    mutable std::atomic<bool> done{false};
    Once() = default;
    Once(const Once& o) : done(o.done.load()) {}
    Once& operator=(const Once& o) {
      done = o.done.load();
      return *this;
    }
  };
  void set_ndof(size_t n, const char* what);
  void check_table(const HeadingTable& t, const char* what);
  MatX interp_matrix(const std::vector<MatX>& table, double omega, const Once& once, const char* what) const;

  size_t ndof_ = 0;
  std::string source_;
  std::vector<std::string> files_;
  std::vector<double> omega_;
  std::vector<MatX> a_, b_;
  io::MaskX rad_present_;
  std::optional<MatX> a_zero_, a_inf_, c_, mass_;
  io::MaskX c_present_;
  std::optional<HeadingTable> excitation_, haskind_, rao_;
  std::optional<io::WamitMmx> mmx_;
  std::optional<MeanDrift> drift_[3];
  std::optional<Qtf> qtf_[2];
  Once warn_a_, warn_b_, warn_x_, warn_r_;
  friend HydroDatabase extract_body(const HydroDatabase& db, size_t body);
};

/// The 6x6 block (bi, bj) (0-based bodies) of a 6N x 6N matrix.
MatX body_block(const MatX& m, size_t bi, size_t bj);
/// Single-body database of body `body` (0-based): diagonal 6x6 blocks of A, B,
/// A(0), A(inf), C, mass; its 6 rows of excitation, RAO, drift and QTF. The
/// body-to-body coupling is dropped (use the full database for coupled analysis).
HydroDatabase extract_body(const HydroDatabase& db, size_t body);

}  // namespace coral::hydro
