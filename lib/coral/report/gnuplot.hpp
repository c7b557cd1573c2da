#pragma once
/// Low-level gnuplot process handling used by plot.cpp (and by report bundles).
/// Most callers want write_figure & co. in plot.hpp instead.
#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

namespace coral::report {

/// Absolute path of the `gnuplot` executable found on PATH.
/// Throws coral::ConfigError("gnuplot not found: install gnuplot-nox (make deps)").
std::filesystem::path find_gnuplot();

/// What the installed gnuplot and fonts offer, probed once per process.
struct GnuplotSetup {
  std::filesystem::path executable;
  bool has_pngcairo = false;  ///< else the libgd `png` terminal is used
  bool has_svg = false;
  std::string font;           ///< "DejaVu Sans", "Liberation Sans" or "Sans" (fontconfig's choice)
};
/// Probes (and caches) the setup; throws ConfigError when gnuplot is missing or has no PNG
/// or SVG terminal.
const GnuplotSetup& gnuplot_setup();

/// `text` as a gnuplot single-quoted string literal: ' doubled, control characters
/// (newlines, tabs) replaced by spaces. Use with terminals in `noenhanced` mode.
std::string gnuplot_quote(std::string_view text);

/// Feeds `script` to one gnuplot process through a gnuplot-iostream pipe, waits for it to
/// exit, then checks that every file in `outputs` exists and is non-empty. On failure
/// (non-zero exit, missing/empty output) removes the outputs and throws coral::Error with
/// `what` and gnuplot's stderr; gnuplot warnings of a successful run go to log::warning.
void run_gnuplot(const std::string& script, const std::vector<std::filesystem::path>& outputs,
                 const std::string& what);

}  // namespace coral::report
