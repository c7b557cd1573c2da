#pragma once
/// The case file as plain data (SI values), parsed and validated against
/// CASE-FORMAT.md. Each section keeps the SourceLocation of the items that
/// later stages may still reject (e.g. a WAMIT path that does not exist), so
/// every error names file, line and key. Model objects (spectra, bodies,
/// members) are built from these structs by the tools.
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "coral/core/error.hpp"
#include "coral/core/types.hpp"
#include "coral/io/case_lines.hpp"
#include "coral/io/case_connectors.hpp"
#include "coral/io/case_decay.hpp"
#include "coral/io/case_derrick.hpp"
#include "coral/io/case_loads.hpp"
#include "coral/io/case_sim.hpp"

namespace coral::io {

class CaseNode;

struct EnvironmentSpec {
  double water_depth = 0.0;        ///< [m] > 0 (finite depth)
  double water_density = 1025.0;   ///< [kg/m^3]
  double gravity = 9.80665;        ///< [m/s^2]
  double air_density = 1.225;      ///< [kg/m^3]
};

struct SpreadingSpec {
  std::string type;                ///< "cos2s" | "mitsuyasu" (empty: unidirectional)
  double s = 10.0;                 ///< cos2s exponent s, or Mitsuyasu s_max
  std::optional<double> wind_speed;///< [m/s] Mitsuyasu s_max from wind speed when s_max is not given
  int directions = 15;             ///< number of discrete directions
  SourceLocation where;
};

struct WaveSpec {
  std::string spectrum = "none";   ///< jonswap | pierson-moskowitz | table | regular | none
  double hs = 0.0, tp = 0.0;       ///< [m], [s]
  std::optional<double> gamma;     ///< JONSWAP peak enhancement (default 3.3)
  double height = 0.0, period = 0.0;  ///< regular wave [m], [s]
  std::vector<double> table_omega, table_s;  ///< tabulated spectrum [rad/s], [m^2 s/rad]
  double heading_deg = 0.0;        ///< direction of propagation
  SpreadingSpec spreading;
  SourceLocation where;
};

struct WindSpec {
  std::string spectrum = "none";   ///< api | npd | constant | none
  double speed = 0.0;              ///< [m/s] 1-hour mean at reference height
  double reference_height = 10.0;  ///< [m]
  double heading_deg = 0.0;
  std::optional<double> turbulence_intensity;
  double api_peak_coefficient = 0.025;
  std::string discretisation = "equal-area";
  SourceLocation where;
};

struct CurrentSpec {
  double heading_deg = 0.0;
  std::vector<double> depth, speed;  ///< [m] below MWL (ascending), [m/s]
  bool defined() const { return !depth.empty(); }
  /// Speed at depth d [m] below MWL (linear between points, constant beyond).
  double speed_at(double d) const;
};

struct SeaStateSpec {
  std::string name;
  WaveSpec waves;
  WindSpec wind;
  CurrentSpec current;
  SourceLocation where;
};

struct WamitSpec {
  std::filesystem::path prefix;    ///< resolved against the case folder
  double ulen = 1.0;               ///< [m]
  int body_index = 1;              ///< 1-based body of a multi-body run
  enum class Weight { kNotIncluded, kIncluded, kOtherMass } weight = Weight::kNotIncluded;
  double weight_mass = 0.0;        ///< [kg] mass whose weight term the file holds (kOtherMass)
  Vec3 weight_cog = Vec3::Zero();  ///< [m] body frame
  /// [rad/s] upper end of the state-space fit band (key state_space_omega_max, > 0); 0 = auto
  /// (hydro/state_space_fit.hpp eq. 1). coral-irf --ss-omega-max overrides it.
  double state_space_omega_max = 0.0;
  SourceLocation where;
};

struct MorisonMemberSpec {
  std::string name;
  Vec3 end_a = Vec3::Zero(), end_b = Vec3::Zero();  ///< body frame [m]
  double diameter = 0.0;           ///< [m] circular section (0 when rectangular)
  double width = 0.0, height = 0.0;///< [m] rectangular section (width along body-frame horizontal normal)
  double inner_diameter = 0.0;     ///< [m] open/flooded core (moonpool), reduces displaced area only
  std::string loads;               ///< "full" | "drag" (resolved default at build)
  double cd = 0.0, ca = 0.0;
  std::optional<double> cm;        ///< default 1 + ca
  double axial_cd = 0.0, axial_ca = 0.0;
  double end_plate_area = 0.0, end_plate_ca = 0.0, end_plate_cd = 0.0;  ///< [m^2], heave plate / keel at end_b
  std::optional<bool> buoyancy;    ///< default: true on a body without WAMIT data, false otherwise
  int elements = 10;
  SourceLocation where;
};

struct WindAreaSpec {
  double area = 0.0, cs = 1.0, ch = 1.0;  ///< [m^2]
  std::optional<double> coefficient;       ///< [N/(m/s)^2]
  Vec3 centre = Vec3::Zero();              ///< body frame [m]
  SourceLocation where;
};

struct BodySpec {
  std::string name;
  Vec3 position = Vec3::Zero();        ///< reference point, inertial frame at rest [m]
  Vec3 orientation_deg = Vec3::Zero(); ///< roll, pitch, yaw at rest
  bool has_mass_matrix = false;
  Mat6 mass_matrix = Mat6::Zero();     ///< about reference point, body axes
  double mass = 0.0;                   ///< [kg]
  Vec3 cog = Vec3::Zero();             ///< [m] body frame
  Mat3 inertia_cog = Mat3::Zero();     ///< [kg m^2] about the CoG, body axes
  std::optional<WamitSpec> wamit;
  Mat6 linear_stiffness = Mat6::Zero();
  Mat6 linear_damping = Mat6::Zero();
  Mat6 quadratic_damping = Mat6::Zero();
  std::vector<MorisonMemberSpec> members;
  std::vector<WindAreaSpec> wind_areas;
  std::optional<ExternalForceSpec> external_force;  ///< time-domain tests (case_loads.hpp)
  SourceLocation where;
};

struct FrequencyAnalysisSpec {
  std::vector<double> omega;           ///< [rad/s] ascending
  bool from_periods = false;           ///< grid given as periods
  std::vector<double> headings_deg{0.0};
  double drag_tolerance = 1e-3;        ///< relative change of linearised damping
  int drag_max_iterations = 50;
  /// Mooring stiffness of coral-rao: auto | lines | matrix | none (doc/drafts/lines-statics-extras.md).
  std::string mooring = "auto";
  bool defined = false;
  SourceLocation where;
};

/// How the irregular sea of a time-domain run is discretised (`analysis.time.wave_grid`).
struct WaveGridSpec {
  double omega_min = 0.2;          ///< [rad/s]
  double omega_max = 2.5;          ///< [rad/s]
  /// record-length: d omega = 2 pi / duration (every sum is an inverse FFT, the record does not
  /// repeat within its duration); equal-energy: n components of equal energy; jittered: n
  /// uniform bins with a random frequency inside each.
  std::string method = "record-length";
  int n = 0;                       ///< number of components (equal-energy, jittered)
  bool rayleigh_amplitudes = false;///< random (Rayleigh) amplitudes instead of deterministic ones
  SourceLocation where;
};

/// `analysis.time`: the time-domain run (coral-env, coral-qtf, coral-sim).
struct TimeAnalysisSpec {
  bool defined = false;
  std::string sea_state;           ///< name of the sea state that drives the run (default: the first)
  double duration = 10800.0;       ///< [s]
  double dt = 0.05;                ///< [s]
  double ramp = 0.0;               ///< [s]
  long seed = 1;
  WaveGridSpec wave_grid;
  SourceLocation where;
};

struct OutputPointSpec {
  std::string name, body;
  Vec3 point = Vec3::Zero();           ///< body frame [m]
  SourceLocation where;
};

struct Case {
  std::filesystem::path file;
  std::string name;
  EnvironmentSpec environment;
  std::vector<SeaStateSpec> sea_states;
  std::vector<BodySpec> bodies;
  FrequencyAnalysisSpec frequency;
  TimeAnalysisSpec time;
  DecayAnalysisSpec decay;             ///< analysis.decay (coral-decay; case_decay.hpp)
  DerrickAnalysisSpec derrick;         ///< analysis.derrick (coral-sim dry-body loads; case_derrick.hpp)
  SimulationSpec simulation;           ///< analysis.simulation (coral-sim; case_sim.hpp)
  std::vector<OutputPointSpec> points;
  std::vector<LineTypeSpec> line_types;
  std::vector<LineSpec> lines;
  std::vector<ConnectorSpec> connectors;  ///< `connectors:` (case_connectors.hpp)
  std::vector<EventSpec> events;          ///< `events:` (case_connectors.hpp)
  std::vector<std::string> unparsed_sections;  ///< present sections this version does not read (lines, ...)

  /// Index of a body by name, or -1.
  int body_index(const std::string& name) const;
  /// Index of a sea state by name, or -1.
  int sea_state_index(const std::string& name) const;
};

/// Parses and validates a whole case (throws InputError with location).
Case parse_case(const CaseNode& root);
/// Loads a case file, applies --set overrides and parses it.
Case read_case(const std::filesystem::path& file, const std::vector<std::string>& overrides = {});

}  // namespace coral::io
