// Case-file sections of the grid generators: [grid] (type, quality and output keys) and its
// sub-sections [grid.box], [grid.ogrid], [grid.foil], [grid.annulus]. The schemas are declared
// in grid_case.cpp; `carena run` with [case] job = "grid" and `carena grid generate` read them.
#pragma once

#include <string>
#include <vector>

#include "grid/block.hpp"
#include "grid/quality.hpp"

namespace carena {
class Section;
class Case;
}  // namespace carena

namespace carena::grid {

/// Generator parameters of every type, read and checked from the case (nothing generated).
struct GridSpec {
  std::string type;  ///< "box", "ogrid", "foil" or "annulus"
  QualityOptions quality;
  /// "overset": each [[grid.component]]'s priority and group (a component of its own has the
  /// group -2 - its index).
  std::vector<int> priority, group;
};

/// Reads [grid] and its generator's sub-section; bad values throw carena::InputError naming the
/// file, line and key.
GridSpec read_grid_spec(Case& config);

/// Generates the grid the case describes (as read by read_grid_spec). Generator errors are
/// reported as carena::InputError on the case file.
Grid generate_grid(Case& config);

}  // namespace carena::grid
