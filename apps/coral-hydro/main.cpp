/// coral-hydro: hydrodynamic database of a column-and-pontoon hull in WAMIT format, made without a
/// diffraction code (MacCamy-Fuchs columns, strip theory, Haskind damping, Kramers-Kronig added mass).
#include "common/tool.hpp"
#include "coral/core/error.hpp"
#include "hydro_run.hpp"

namespace po = boost::program_options;

int main(int argc, char** argv) {
  coral::app::ToolInfo info;
  info.name = "coral-hydro";
  info.synopsis = "WAMIT-format hydrodynamic database of a column/pontoon/heave-plate hull";
  info.description =
      "Builds the first-order hydrodynamic database of every body of CASE from its morison_members\n"
      "(vertical circular buoyant members: MacCamy-Fuchs columns; other buoyant members: strip theory;\n"
      "non-buoyant members: their end plates only), on the frequencies of analysis.frequency extended\n"
      "to --omega-top, with damping from the Haskind relation and A(w) from A(inf) by Kramers-Kronig.\n"
      "Water depth, density and gravity from environment. Writes to the output folder:\n"
      "  PREFIX.1     added mass and damping (PER = -1 and PER = 0 rows included), WAMIT non-dimensional\n"
      "  PREFIX.3     excitation per unit amplitude, every heading of the output grid\n"
      "  PREFIX.hst   hydrostatic restoring without the weight term\n"
      "  PREFIX.9     mean drift (pressure-file layout; columns only, surge/sway/yaw; zero elsewhere)\n"
      "  PREFIX.mmx   displaced volume and centre of buoyancy per body (no mass matrix): the buoyancy at rest\n"
      "  README.md    method, limits, the command that regenerates the folder\n"
      "  summary.json member roles, hydrostatics, grids, checks\n"
      "ULEN = 1 m. A case can then use the data with bodies[].hydrodynamics.wamit.path: DIR/PREFIX.";
  return coral::app::run_tool(
      argc, argv, info,
      [](po::options_description& o) {
        o.add_options()
          ("prefix", po::value<std::string>()->default_value(""), "file prefix (default: the case name)")
          ("omega-top", po::value<double>()->default_value(0.0),
           "end of the frequency grid [rad/s]; 0 = max(3 w_max, 5)")
          ("digits", po::value<int>()->default_value(17), "significant digits of the WAMIT files (17: exact round trip)")
          ("heading-step", po::value<double>()->default_value(15.0),
           "step of the full-circle output heading grid [deg] (the case headings are added)");
      },
      [](const coral::app::CommonOptions& common, const po::variables_map& vm) {
        coral::app::HydroRunOptions opt;
        opt.prefix = vm["prefix"].as<std::string>();
        opt.omega_top = vm["omega-top"].as<double>();
        opt.heading_step = vm["heading-step"].as<double>();
        opt.digits = vm["digits"].as<int>();
        if (opt.digits < 6 || opt.digits > 17) throw coral::InputError({"--digits", 0, ""}, "must be in [6, 17]");
        if (opt.omega_top < 0) throw coral::InputError({"--omega-top", 0, ""}, "must be >= 0");
        if (!(opt.heading_step > 0 && opt.heading_step <= 90) || std::abs(360.0 / opt.heading_step - std::round(360.0 / opt.heading_step)) > 1e-9)
          throw coral::InputError({"--heading-step", 0, ""}, "must divide 360 and be in (0, 90] deg");
        coral::app::run_hydro(common, opt);
      });
}
