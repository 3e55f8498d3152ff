// The implicit convection-diffusion part of a transport equation's interior row, shared by the
// momentum equations and the scalar transport equations (turbulence quantities, level set):
//   (U^j/J) dphi/dxi^j - (1/J) d/dxi^j (Gamma g^{jl} dphi/dxi^l)
// Convection by second-order upwind or fourth-order upwind-biased differences in each index
// direction (central next to a boundary); diffusion second-order central with the diffusivity
// averaged to the faces, including the non-orthogonal cross terms (left out of the pattern
// where the grid is orthogonal, g^{jl} exactly zero). docs/numerics.md.
#pragma once

#include <array>
#include <vector>

#include "flow/geometry.hpp"
#include "flow/sparse_rows.hpp"

namespace carena::flow {

/// First-order upwind is monotone (a positive scheme: with a diagonal destruction term the
/// matrix is an M-matrix on orthogonal grids); the turbulence equations use it by default.
enum class ConvectionScheme { SecondOrderUpwind, FourthOrderUpwindBiased, FirstOrderUpwind };

/// Forwards to a SparseRows, or drops the entries (right-hand side only).
struct RowSink {
  SparseRows* rows = nullptr;
  void begin_row(std::size_t r) {
    if (rows) rows->begin_row(r);
  }
  void add(long col, double value) {
    if (rows) rows->add(col, value);
  }
};

/// Adds the entries of interior point n: `contravariant` holds U^j / J per point, `diffusivity`
/// Gamma per point. The row's last entries: where the row so far holds only n's diagonal and n
/// lies three points inside its block (second-order upwind, no cross metric), they are
/// appended (SparseRows::append), after which the row takes no add().
void add_convection_diffusion(const Geometry& geometry, ConvectionScheme scheme,
                              const std::array<std::vector<double>, 3>& contravariant,
                              const std::vector<double>& diffusivity, std::size_t n, RowSink& a);

}  // namespace carena::flow
