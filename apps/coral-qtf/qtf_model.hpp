#pragma once
/// coral-qtf: the data of a run (second-order tables per WAMIT database, sea-state results,
/// the realisation) shared by the run, the CSV/JSON writers and the plots.
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "common/tool.hpp"
#include "coral/env/spreading.hpp"
#include "coral/env/wave_spectrum.hpp"
#include "coral/hydro/qtf_spectra.hpp"
#include "coral/hydro/qtf_synthesis.hpp"
#include "coral/io/case_model.hpp"

namespace coral::app {

struct QtfRunOptions {
  std::string source = "auto";        ///< auto | qtf | newman
  std::string drift_method = "auto";  ///< auto | control_surface | momentum | pressure (or 7/8/9)
  hydro::NewmanForm newman_form = hydro::NewmanForm::kArithmetic;
  size_t spectral_points = 400;       ///< uniform omega points of the frequency-domain integrals
  bool plots = true;
  bool time_series = true;
};

/// One WAMIT database and the case bodies that use it.
struct QtfGroup {
  std::shared_ptr<hydro::HydroDatabase> db;
  std::vector<std::string> body_names;
  std::vector<size_t> db_body;       ///< 0-based body of the WAMIT run, per case body
  double yaw_deg = 0.0;              ///< yaw of the WAMIT frame in the inertial frame
  std::optional<hydro::QtfTable> difference, sum;
  std::string method;                ///< description of the difference-frequency source
  std::vector<size_t> dofs() const;  ///< database DOFs of the bodies, body by body
  std::vector<std::string> notes;
};

struct QtfSeaResult {
  std::string name;
  std::string spectrum, spreading;
  bool regular = false;
  std::vector<hydro::SecondOrderSpectra> spectra;  ///< per group
  std::vector<std::vector<double>> regular_mean, regular_sum_std;  ///< per group, per dof (regular waves)
  std::vector<std::string> notes;
};

struct QtfRealisation {
  std::string sea_state;
  size_t components = 0;
  double dt = 0, duration = 0;
  long seed = 0;
  std::string grid;
  std::vector<hydro::SecondOrderRecord> records;  ///< per group
  double seconds = 0;                             ///< wall time of the synthesis
  bool diagonal_heading = false;
  std::vector<std::string> notes;
};

void run_qtf(const CommonOptions& common, const QtfRunOptions& options);

/// Column name of a body DOF, "<body>.<dof>".
std::string dof_column(const std::string& body, size_t dof);
/// "N" for forces, "N m" for moments (DOF index % 6).
const char* force_unit(size_t dof);

}  // namespace coral::app
