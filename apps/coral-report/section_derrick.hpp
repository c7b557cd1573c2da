#pragma once
/// coral-report: the derrick tie-down section (Yang 2009, ch. 6; doc/drafts/derrick-study.md).
///
/// When done variants of a study wrote `out/derrick.json` (coral-sim with `analysis.derrick`,
/// apps/coral-sim/sim_derrick.hpp), `add_derrick_section` is called after the generic bundle is
/// written and adds to the bundle folder (one storm = one such variant, ordered as in the study):
///   tables/derrick_acc_<sea state>.csv      accelerations at the substructure and derrick CoGs by
///                                           method (coupled, API revised and its bands, API-4F with
///                                           wave and natural periods, with and without the surge
///                                           term), with the motion periods each method uses
///   tables/derrick_bands.csv                hull pitch and heave RMS and peak period per band
///   tables/derrick_breakdown_<body>.csv     inertia / gravity / wind / total / sum of maxima per
///                                           storm and quantity (kN, kN m), total / sum
///   tables/derrick_sf_<body>_<sea state>.csv footing demands and slip / shear / tensile safety factors
///                                           per pretension (rows) and friction factor, cells < 1 flagged
///   figures/derrick_breakdown_<fx|fy|fz|mx|my>.png/.svg   figs. 6.13-6.17 analogues
///   figures/derrick_acc.png/.svg            accelerations by method vs return period
///   figures/derrick_sf_<body>.png/.svg      slip (mu = lowest) and tensile SF vs pretension
/// It inserts the section into report.html (tables with data-table="<name>", figures embedded)
/// and report.md before their "Variants" part, appends its figures to summary.json "figures" and
/// writes summary.json "sections": {"derrick": {tables: [{name, title, csv, header, rows: [[cell]]}],
/// figures: [names], problems: [..]}} where a cell is the printed number (as a JSON number) or
/// its text (labels, "∞"). Dissertation values come from `derrick_reference.json` beside the
/// study file when it exists (templates/studies/derrick_reference.json) and are printed in
/// "Yang 2009" rows and columns. Files are replaced atomically (io::OutputSet).
#include <filesystem>
#include <string>
#include <vector>

#include "coral/report/bundle.hpp"
#include "coral/report/study.hpp"

namespace coral::app {

struct DerrickSection {
  bool present = false;  ///< false: no variant wrote derrick.json (nothing was changed)
  size_t tables = 0, figures = 0;
  std::vector<std::string> problems;  ///< also in summary.json sections.derrick.problems
};

DerrickSection add_derrick_section(const report::Study& study, const std::vector<report::VariantRecord>& records,
                                   const std::filesystem::path& dir, bool plots);

}  // namespace coral::app
