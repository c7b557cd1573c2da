/// coral-static: static equilibrium of every line of a case (FE slender-rod lines with
/// fixed ends; a body end is the body's rest position + point in this version).
#include "common/tool.hpp"
#include "coral/core/error.hpp"
#include "static_run.hpp"

int main(int argc, char** argv) {
  coral::app::ToolInfo info;
  info.name = "coral-static";
  info.synopsis = "static shape and tensions of every line (FE slender rod, Newton)";
  info.description =
      "Solves the static equilibrium of each line of CASE (wet weight, seabed contact and friction,\n"
      "point attachments, optional steady current) with the FE slender-rod model, ends fixed: anchors,\n"
      "fixed/pinned points, and body points at the body's rest position. Writes to the output folder:\n"
      "  equilibrium.json  per line: end_a/end_b tension, horizontal and vertical force, angle,\n"
      "                    laid length, minimum tension and where, tensions at outputs.tension_at,\n"
      "                    Newton convergence (iterations, load steps, residual)\n"
      "  line_shapes.csv   line, s_m, x_m, y_m, z_m, tension_N (effective), wall_tension_N";
  return coral::app::run_tool(
      argc, argv, info,
      [](boost::program_options::options_description& o) {
        o.add_options()("sea-state", boost::program_options::value<std::string>()->default_value(""),
                        "include the steady current of this sea state (default: no current)")(
            "samples", boost::program_options::value<int>()->default_value(4),
            "points per element in line_shapes.csv");
      },
      [](const coral::app::CommonOptions& common, const boost::program_options::variables_map& vm) {
        coral::app::StaticRunOptions opt;
        opt.sea_state = vm["sea-state"].as<std::string>();
        opt.samples_per_element = vm["samples"].as<int>();
        if (opt.samples_per_element < 1 || opt.samples_per_element > 1000)
          throw coral::InputError({"--samples", 0, ""}, "must be in [1, 1000]");
        coral::app::run_static(common, opt);
      });
}
