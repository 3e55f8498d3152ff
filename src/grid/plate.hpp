// Grid of the two-dimensional zero-pressure-gradient flat plate (the NASA Turbulence Modeling
// Resource case 2DZP, https://turbmodels.larc.nasa.gov/flatplate.html): a rectangle from
// x = -upstream to x = length and from y = 0 to y = height, the plate on y = 0 from x = 0 to
// x = length, a symmetry plane on y = 0 ahead of it. The points cluster toward the leading edge
// from both sides (one-sided tanh distributions meeting there with the same spacing) and
// toward the wall (a geometric series, or a tanh). A family of grids, as the TMR's, comes from
// one finest grid by taking every 2^level-th point: the coarser grids are the finer ones with
// every other line removed, which a grid-convergence study needs (Stern et al. 2001).
#pragma once

#include <string>

#include "grid/block.hpp"
#include "grid/distribution.hpp"

namespace carena::grid {

struct PlateParams {
  std::string name = "plate";
  double upstream = 1.0 / 3.0;  ///< length of the symmetry plane ahead of the leading edge
  double length = 2.0;          ///< plate length
  double height = 1.0;          ///< domain height
  int ni_upstream = 49;         ///< finest grid: points from the inflow to the leading edge
  int ni_plate = 225;           ///< finest grid: points along the plate, both edges included
  int nj = 193;                 ///< finest grid: points from the wall to the top
  double first_x = 5e-4;        ///< finest grid: streamwise spacing at the leading edge
  Stretching wall;              ///< finest grid: wall-normal distribution (first spacing at y = 0)
  int level = 0;                ///< every 2^level-th point of the finest grid
  double span = 0.1;            ///< extrusion length along z
  int nk = 2;
};

/// Patches: imin "inflow" (Inflow), imax "outflow" (Outflow), jmin "symmetry" (Symmetry) for
/// x <= 0 and "plate" (Wall) for x >= 0 (the leading-edge point in both; the wall's condition
/// takes it), jmax "top" (FarField), k faces symmetry. Throws carena::Error when a point count
/// does not coarsen to the level (n - 1 divisible by 2^level, at least 2 cells left) or a
/// spacing cannot be met.
Block generate_plate(const PlateParams& params);

}  // namespace carena::grid
