#pragma once
/// Steady (mean) environmental loads on a body for static equilibria and offsets, about the body
/// reference point in inertial axes, evaluated on the rest geometry:
///  - wind on the wind areas (THEORY-NOTES §2; API RP 2SK): F = ½ ρ_air C_s C_h A V₁₀² or
///    F = C V₁₀² along the wind heading, V₁₀ the 1-hour mean at 10 m of the sea state's profile
///    (power law for api/constant, NPD logarithmic for npd); moment from the centre of pressure;
///  - current drag on the Morison strips (THEORY-NOTES §3, dissertation eq. 2.103):
///    f = ½ ρ C_d D |u_n| u_n per direction of the section plus the axial drag on π D, and the end
///    plates' axial drag, with u the current at the strip centre;
///  - mean wave drift (Pinkster 1980): F = 2 ∫ S(ω) Σ_β D_β(ω) Re Q⁻(ω, ω; β) dω on the QTF diagonal
///    (.12d) or the mean-drift coefficients (.7/.8/.9), as coral-qtf computes it (qtf_spectra.hpp);
///    regular waves: a² Re Q⁻(ω, ω).
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "coral/core/types.hpp"
#include "coral/env/spreading.hpp"
#include "coral/env/wave_spectrum.hpp"
#include "coral/hydro/hydro_database.hpp"
#include "coral/hydro/morison_member.hpp"
#include "coral/hydro/qtf_table.hpp"
#include "coral/io/case_model.hpp"

namespace coral::freq {

/// Mean wind speed at 10 m [m/s] of a sea state's wind (0 for spectrum none).
double mean_wind_speed_10m(const io::WindSpec& wind);

/// Steady wind load on the wind areas of a body at rest (position X0, rotation R0) [N, N m].
Vec6 mean_wind_load(const std::vector<io::WindAreaSpec>& areas, const Vec3& position, const Mat3& rotation,
                    const io::WindSpec& wind, double air_density);

/// Steady current drag on a body's Morison strips and end plates [N, N m]; `current(x)`: velocity at x [m/s].
Vec6 mean_current_drag(const hydro::MorisonBody& members, const std::function<Vec3(const Vec3&)>& current);

/// Difference-frequency table whose diagonal gives the mean drift: the .12d QTF when present,
/// otherwise the mean-drift coefficients (.7 control surface, then .9 pressure, then .8 momentum).
/// nullopt when the database has neither. `source`: description.
std::optional<hydro::QtfTable> drift_table(const hydro::HydroDatabase& db, std::string* source = nullptr);

/// Mean wave drift on body `db_body` (0-based body of the WAMIT run) of a database whose axes are
/// yawed by `yaw` [rad] in the inertial frame, for a sea (spectrum + spreading about heading
/// `heading_rad`, `directions` bins; a regular spectrum uses its amplitude) [N, N m], inertial axes.
Vec6 mean_drift_load(const hydro::QtfTable& table, size_t db_body, double yaw, const env::WaveSpectrum& spectrum,
                     const env::DirectionalSpreading& spreading, size_t directions, double heading_rad);

}  // namespace coral::freq
