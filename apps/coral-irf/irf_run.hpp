#pragma once
/// The coral-irf job: read the case's WAMIT databases, compute kernels and checks, write outputs.
#include <string>
#include <vector>

#include "common/tool.hpp"
#include "coral/hydro/hydro_database.hpp"
#include "coral/hydro/retardation.hpp"
#include "coral/hydro/state_space.hpp"
#include "coral/hydro/state_space_fit.hpp"
#include "coral/io/output_set.hpp"

namespace coral::app {

struct IrfRunOptions {
  hydro::RetardationOptions retardation;
  bool auto_check_band = true;  ///< check band below the first irregular-frequency spike
  int ss_order = 0;             ///< 0 none, -1 auto, else fixed order per pair
  int ss_max_order = 10;
  double ss_tolerance = 0.01;   ///< target e_K of the automatic order (hydro/state_space_fit.hpp)
  double ss_omega_max = -1.0;   ///< [rad/s] fit band end: > 0 given, 0 automatic, < 0 the case key (else automatic)
  bool plots = true;
};

/// Results of one WAMIT database.
struct IrfGroup {
  const hydro::HydroDatabase* db = nullptr;
  std::vector<std::string> dof_labels;  ///< "<body>.<dof>" for the database's 6N DOFs
  std::vector<std::string> body_names;  ///< per database body
  hydro::RetardationResult result;
  hydro::RadiationFit ss;               ///< state-space fit, band, quality, stability, passivity (with --state-space)
  std::vector<hydro::PairFit> fits;     ///< the pairs of ss (for the plots)
  MatX a_inf_fit;                       ///< A(inf) used for K(i w) of the fits (Ogilvie, as coral-sim)
};

void run_irf(const CommonOptions& common, const IrfRunOptions& options);

/// Writes the plots of one group (irf_, damping_, added_mass_ per body).
void write_irf_plots(io::OutputSet& out, const IrfGroup& g);

}  // namespace coral::app
