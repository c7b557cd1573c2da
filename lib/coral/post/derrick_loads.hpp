#pragma once
/// Derrick tie-down design outputs (Yang 2009, ch. 6; THEORY-NOTES §9; doc/drafts/derrick.md):
///
/// 1. Load breakdown of a dry rigid body (derrick, substructure) carried by the hull, every quantity
///    in the deck (hull) frame, moments about the footing level P:
///      inertia  F_I = −m a_G,             M_I = −[(G − P) × m a_G + I α + ω × (I ω)],  I = R I_G Rᵀ
///      gravity  F_g = m (0, 0, −g),       M_g = (G − P) × F_g          (the heeled-frame weight)
///      wind     F_w, M_w (about P)        (½ ρ_air C_s C_h A |V_r| V_r, sim/load_wind.hpp)
///      total    = inertia + gravity + wind = the load the footings carry (Newton: Σ R = −total).
/// 2. Accelerations at deck points: the record maximum of the horizontal magnitude and of the
///    vertical component ("coupled analysis"); API RP 4F (dissertation § 6.7):
///      a_x = r θ_max (2π/T_θ)² + g sin θ_max,   a_z = z_max (2π/T_z)² + r_h θ_max (2π/T_θ)²,
///    r the distance of the point from the rotation centre, r_h its horizontal part, θ_max and z_max
///    the maxima of the wave-band tilt and heave; evaluated with the natural periods (given) and with
///    the wave periods (spectral peak of the wave-band record); "API revised": the low-, wave- and
///    high-frequency maxima of the acceleration record (bands split by FFT) added.
/// 3. Total force maximum vs the sum of the maxima of the components (§ 6.8).
/// 4. Bolted footing checks (tables 6.6–6.8): slip capacity μ (n_b T₀ + W_share) vs the force along
///    the rail, shear capacity n_v R_v vs the force across it, tensile capacity per bolt R_t − T₀ vs
///    the uplift per bolt max(−F_z, 0)/n_b; safety factor = capacity / maximum demand (< 1 flagged).
#include <array>
#include <span>
#include <string>
#include <vector>

#include "coral/core/types.hpp"

namespace coral::post {

enum class Band { low = 0, wave = 1, high = 2 };

/// Splits uniformly sampled records into frequency bands by FFT (FFTW r2c/c2r, planned once for the
/// length). A bin of frequency f_k = k/(n dt) belongs to: low when k = 0 or 1/f_k > low_period,
/// high when 1/f_k < high_period, wave otherwise; low + wave + high reproduces the record.
class BandSplitter {
 public:
  BandSplitter(size_t n, double dt, double low_period, double high_period);  ///< n >= 4, dt > 0, low > high > 0
  ~BandSplitter();
  BandSplitter(const BandSplitter&) = delete;
  BandSplitter& operator=(const BandSplitter&) = delete;
  size_t size() const { return n_; }
  /// The band part of x (size n) into out (size n).
  void band(std::span<const double> x, Band b, std::span<double> out);
  /// Period [s] of the largest periodogram bin of x inside band b (k > 0); 0 when the band is empty.
  double peak_period(std::span<const double> x, Band b);
  /// Same for the sum of the periodograms of two records (e.g. roll and pitch).
  double peak_period(std::span<const double> x, std::span<const double> y, Band b);

 private:
  Band band_of(size_t k) const;
  void forward(std::span<const double> x);
  size_t n_;
  double dt_, low_, high_;
  double* real_ = nullptr;
  void* spec_ = nullptr;   // fftw_complex[n/2 + 1]
  void* fwd_ = nullptr;    // fftw_plan
  void* inv_ = nullptr;
  std::vector<double> power_;
};

/// API RP 4F accelerations (dissertation § 6.7) with the periods stated.
struct Api4f {
  double theta_max = 0.0, z_max = 0.0;        ///< [rad], [m]
  double period_theta = 0.0, period_z = 0.0;  ///< [s] used
  double horizontal = 0.0, vertical = 0.0;    ///< [m/s²]
  /// Extension for compliant hulls (TLP surge): + x_max (2π/T_x)² with the wave-band maximum
  /// horizontal offset x_max [m] and its period T_x [s] (the dissertation's API-4F row includes it).
  double x_max = 0.0, period_x = 0.0, horizontal_with_surge = 0.0;
};
/// r, r_h [m]; θ_max [rad]; z_max [m]; periods [s] (> 0, else the terms are 0); g [m/s²];
/// x_max [m], period_x [s] for the surge-extended value (0: horizontal_with_surge = horizontal).
Api4f api4f(double r, double r_h, double theta_max, double period_theta, double z_max, double period_z, double g,
            double x_max = 0.0, double period_x = 0.0);

/// Accelerations of one point: record maxima of |(a_x, a_y)| and |a_z| in total and per band.
struct PointAccelerations {
  std::string point;
  double coupled_horizontal = 0.0, coupled_vertical = 0.0;  ///< [m/s²] maxima of the full record
  std::array<double, 3> band_horizontal{}, band_vertical{};  ///< [m/s²] maxima of the band records
  double revised_horizontal = 0.0, revised_vertical = 0.0;   ///< [m/s²] Σ of the band maxima
  Api4f api_natural, api_wave;                               ///< natural / wave periods
};

/// Band maxima and their sums for records ax, ay, az (same length as the splitter).
void band_maxima(BandSplitter& split, std::span<const double> ax, std::span<const double> ay,
                 std::span<const double> az, PointAccelerations& out);

/// Motion of the hull needed by API-4F: wave-band maxima of the tilt |(roll, pitch)| [rad] and of
/// heave [m], and the peak periods of their wave-band records [s].
struct WaveMotion {
  double theta_max = 0.0, z_max = 0.0, period_theta = 0.0, period_z = 0.0;
  double x_max = 0.0, period_x = 0.0;  ///< wave-band max |(surge, sway)| [m] and its peak period [s]
};
/// surge and sway may be empty (x_max = 0).
WaveMotion wave_motion(BandSplitter& split, std::span<const double> roll, std::span<const double> pitch,
                       std::span<const double> heave, std::span<const double> surge = {},
                       std::span<const double> sway = {});

/// Per band (low, wave, high): RMS of the band record about its mean [unit of x] and the period of its largest
/// periodogram bin [s] (0: empty band). With y given, the pair is one vector (e.g. roll and pitch):
/// RMS of |(x, y)| and the peak of the summed periodograms. The band RMS of the tables 6.10-6.12
/// columns "pitch RMS" and "heave RMS", used to tell wave-band from resonant (high band) response.
struct BandStatistics {
  std::array<double, 3> rms{}, peak_period{};
};
BandStatistics band_statistics(BandSplitter& split, std::span<const double> x, std::span<const double> y = {});

/// Kinematics of a rigid dry body at one instant (inertial axes).
struct DryBodyKinematics {
  double mass = 0.0;                  ///< [kg]
  Mat3 inertia_body = Mat3::Zero();   ///< [kg m²] about the CoG, body axes
  Mat3 rotation = Mat3::Identity();   ///< body → inertial
  Vec3 cog = Vec3::Zero();            ///< [m] inertial position of G
  Vec3 acceleration = Vec3::Zero();   ///< [m/s²] of G
  Vec3 angular_velocity = Vec3::Zero(), angular_acceleration = Vec3::Zero();  ///< [rad/s], [rad/s²]
};

/// (force, moment) pairs in the deck frame [N, N m]; moments about the footing level.
struct LoadBreakdown {
  Vec6 inertia = Vec6::Zero(), gravity = Vec6::Zero(), wind = Vec6::Zero(), total = Vec6::Zero();
};

/// Adds the inertia and gravity of body k about P [m, inertial] and the wind `wind_p` (force and
/// moment about P, inertial axes) to `out`, resolved in the deck frame of hull rotation `hull`.
void add_dry_body_loads(const DryBodyKinematics& k, const Vec3& p, const Vec6& wind_p, const Mat3& hull, double g,
                        LoadBreakdown& out);

/// Maxima of a breakdown record: per quantity (fx, fy, fz, mx, my, mz, horizontal |(fx, fy)|,
/// overturning |(mx, my)|) the maxima of |component| and of |total|, their sum and the ratio.
struct BreakdownMaxima {
  static constexpr int kQuantities = 8;
  static const std::array<const char*, kQuantities>& names();
  std::array<double, kQuantities> inertia{}, gravity{}, wind{}, total{}, sum{}, ratio{};
};
BreakdownMaxima breakdown_maxima(std::span<const LoadBreakdown> record);

/// Maximum footing demands over a set of footings and time [N]: |F| along the rail (slip), across
/// it (shear), uplift max(−F_z, 0); and the footing index where each occurs.
struct FootingDemand {
  double slip = 0.0, shear = 0.0, uplift = 0.0;
  int slip_at = -1, shear_at = -1, uplift_at = -1;
};
/// fx, fy, fz[f][t]: reactions of footing f on the upper body, deck frame; slip_axis 0 (x) or 1 (y).
FootingDemand footing_demand(const std::vector<std::vector<double>>& fx, const std::vector<std::vector<double>>& fy,
                             const std::vector<std::vector<double>>& fz, int slip_axis);

struct BoltCheck {
  double pretension = 0.0, friction = 0.0;           ///< [N], [-]
  double slip_capacity = 0.0, slip_sf = 0.0;         ///< [N]
  double shear_capacity = 0.0, shear_sf = 0.0;       ///< [N]
  double tension_per_bolt = 0.0;                     ///< [N] demand
  double tensile_capacity = 0.0, tensile_sf = 0.0;   ///< [N] per bolt R_t − T₀; SF +inf without uplift
  bool below_one = false;                            ///< any SF < 1
};
/// n_b bolts (tension, slip), n_v shear bolts, R_t, R_v per bolt [N], weight share per footing [N].
BoltCheck bolt_check(const FootingDemand& d, double pretension, double friction, int n_b, int n_v, double r_t,
                     double r_v, double weight_share);

}  // namespace coral::post
