#pragma once
/// Writes Figures, HeatMaps and Panels as PNG + SVG through gnuplot (gnuplot-iostream).
///
/// One gnuplot process per call: the data go inline as datablocks, the plot is drawn
/// once on the PNG terminal (pngcairo, else png) and once on the SVG terminal, the call
/// waits for gnuplot to exit and checks both files exist and are non-empty. The caller
/// chooses the paths (tools pass io::OutputSet::reserve names and commit on success);
/// an empty path skips that format. Failures throw coral::Error carrying gnuplot's
/// message (and remove what was written); a missing gnuplot is a coral::ConfigError.
/// Structural problems that gnuplot cannot draw (x/y length mismatch, z not matching
/// the grids, figures not fitting the panel) throw coral::Error before gnuplot starts.
#include <filesystem>
#include <optional>

#include "coral/report/figure.hpp"

namespace coral::report {

/// Image size: pixels for the PNG, the same numbers as SVG user units.
struct ImageSize {
  int width = 1000;
  int height = 700;
};

/// Default size of a panel: 550 x 400 per cell (2 x 3 -> 1650 x 800).
ImageSize panel_size(int rows, int cols);

void write_figure(const Figure& figure, const std::filesystem::path& png_path,
                  const std::filesystem::path& svg_path, ImageSize size = {});

void write_heat_map(const HeatMap& map, const std::filesystem::path& png_path,
                    const std::filesystem::path& svg_path, ImageSize size = {});

/// Size defaults to panel_size(panel.rows, panel.cols).
void write_panel(const Panel& panel, const std::filesystem::path& png_path,
                 const std::filesystem::path& svg_path, std::optional<ImageSize> size = {});

}  // namespace coral::report
