// PNG plots of line data through matplotlib (Debian's python3-matplotlib under /usr/bin/python3).
// The data travel as a small JSON file next to the PNG; when matplotlib is missing, the plot is
// skipped with a warning and the data file stays, so nothing of the run is lost.
#pragma once

#include <array>
#include <filesystem>
#include <string>
#include <vector>

namespace carena::io {

struct Series {
  std::string label;
  std::vector<double> x;
  std::vector<double> y;
  std::string style = "-";  ///< matplotlib format string: "-", "--", "o", "k-", ...
  /// A value per point: drawn as coloured dots (a map of a field over scattered points) with a
  /// colour bar named by the label, over colour_range.
  std::vector<double> colour{};
  std::array<double, 2> colour_range{0.0, 1.0};
};

struct Panel {
  std::string title;
  std::string xlabel;
  std::string ylabel;
  std::vector<Series> series;
  bool equal_axes = false;  ///< trajectories
  bool invert_y = false;    ///< e.g. Earth y to starboard drawn downwards
};

/// Writes `png` with the panels stacked vertically. Returns false (and logs a warning) when the
/// plot could not be made; the data file `png` + ".json" is kept either way.
bool plot_png(const std::filesystem::path& png, const std::vector<Panel>& panels,
              const std::string& title = "");

}  // namespace carena::io
