// The overset coupling of the flow solver (issue 7, sections 2 and 3; docs/overset.md): the
// assembler's connectivity (carena::overset::Connectivity) mapped onto the solver's stored
// points. Every stored point is active (its discretized equations are solved), interpolated (a
// receptor: phi_r - sum_n w_n phi_n = 0 over its donor cell's 8 nodes; an orphan: phi_o minus
// the mean of its active neighbours) or a hole (phi frozen). The interpolation rows replace the
// discretized equations in the momentum, pressure and scalar matrices, so the solves converge
// across grids; interpolate() is the same relation applied explicitly (after the velocity
// correction). Over MPI ranks every rank assembles the whole grid's connectivity (the same on
// all) and keeps the rows of its own points; a donor node that another rank stores becomes an
// extra column of the implicit systems (its global unknown, remote_unknowns()) and its value
// comes through MPI wherever the rows are applied explicitly (extend(), interpolate()).
#pragma once

#include <mpi.h>

#include <array>
#include <cstddef>
#include <string>
#include <vector>

#include "flow/layout.hpp"
#include "flow/transport_stencil.hpp"
#include "grid/block.hpp"
#include "grid/split.hpp"
#include "overset/assembler.hpp"
#include "overset/connectivity.hpp"

namespace carena::flow {

/// The case file's [flow.overset] and the blocks' overset ranks.
struct OversetSettings {
  overset::AssemblyOptions assembly;
  /// Mass-conserving fringes: the faces between a grid's active points and its inner fringe
  /// (receptors of a hole or of an overlap with a better grid) carry the interpolated velocity's
  /// flux plus one correction per enclosed region (body) that makes its net flux zero; the
  /// pressure correction
  /// sees them as closed (docs/overset.md). Off: every fringe face is coupled implicitly.
  bool conservative = false;
  /// Conservative coupling: between the outer iterations of a step the closed faces' fluxes
  /// move by this fraction of their change, F_k = F_(k-1) + w (F~_k - F_(k-1)), from the
  /// unrelaxed flux of the step's first iteration. The lagged faces otherwise carry an
  /// oscillation that the momentum residual does not show (the cylinder's side force jittered,
  /// rms step change 4.4e-4, at outer_tolerance 1e-3; docs/overset.md). The fixed point of the
  /// outer iterations does not depend on it; their lag |F~_k - F_(k-1)| / |F_(k-1)| is one of
  /// the outer iterations' residuals.
  double fringe_relaxation = 0.5;
  /// Bodies moving relative to each other: the connectivity of the next step is assembled in
  /// its own thread (overset::LaggedAssembler) while the flow solver works on this one, from
  /// the positions the prescribed motion gives at t + dt. A step whose time differs from the
  /// one foreseen (a step from a target CFL, the last step clipped to t_end) assembles
  /// directly.
  bool lagged = true;
  /// Per grid block (empty: every block 0): a higher priority wins a point.
  std::vector<int> priority;
  /// Per grid block (empty: each block its own): blocks that move together.
  std::vector<int> group;
};

enum class OversetRole : char { Active = 0, Interpolated = 1, Hole = 2 };

class OversetRows {
 public:
  OversetRows() = default;
  /// Maps `con` (assembled from the blocks of `grid` in their order) onto the layout's stored
  /// points. The layout's blocks are those of `grid`, or, with `origin`, blocks cut from them
  /// (grid::split_grid: origin[b] places layout grid block b in `grid`). Over several ranks
  /// collective: every rank passes the same connectivity.
  OversetRows(const grid::Grid& grid, const Layout& layout, const overset::Connectivity& con,
              const std::vector<grid::BlockOrigin>& origin = {});

  bool any() const { return !role_.empty(); }
  OversetRole role(std::size_t q) const {
    return role_.empty() ? OversetRole::Active : static_cast<OversetRole>(role_[q]);
  }
  /// Whether q's row is an interpolation or a frozen value rather than its equation.
  bool replaced(std::size_t q) const { return !role_.empty() && role_[q] != 0; }
  /// A hole, or an orphan without active neighbours: its row holds it at a given value.
  bool frozen(std::size_t q) const {
    if (role_.empty() || role_[q] == 0) return false;
    const long r = row_of_[q];
    return r < 0 || rows_[static_cast<std::size_t>(r)].donors.empty();
  }
  /// A receptor of an inner fringe (around a hole or a better grid's region), whose faces with
  /// active points close the grid's active region on the inside.
  bool inner(std::size_t q) const { return !inner_.empty() && inner_[q] != 0; }
  /// The row of a replaced point: 1 at q and -w at its donors (interpolated), 1 at q (hole).
  void add_row(std::size_t q, RowSink& a) const;
  /// phi at every interpolated point from its donors (repeated while donors are themselves
  /// interpolated, to 1e-14 of the field's scale), `hole_value` at holes (NaN: left as is).
  /// Owned points only: exchange the field's copies before (donors) and after. Collective.
  /// `only` (one flag per stored point): interpolate just the flagged receptors, the others
  /// keeping their values.
  void interpolate(std::vector<double>& phi, double hole_value,
                   const std::vector<char>* only = nullptr) const;
  /// Other ranks' points that the rows here take as donors, as their global unknowns: column
  /// stored points + k of the implicit systems is remote_unknowns()[k] (empty on one rank).
  const std::vector<long>& remote_unknowns() const { return remote_.unknown; }
  /// The stored points here that other ranks' rows take as donors.
  const std::vector<std::size_t>& sent_donors() const { return remote_.send; }
  /// The columns the rows may reference: the layout's stored points, then the remote donors.
  std::size_t columns() const { return stored_ + remote_.unknown.size(); }
  /// phi (one value per stored point) followed by the remote donors' values: the vector that
  /// the rows multiply. Collective over the layout's ranks.
  void extend(const std::vector<double>& phi, std::vector<double>& out) const;
  /// The vector the rows multiply: phi itself on one rank (or without overset rows), else phi
  /// extended into `buffer` (collective).
  const std::vector<double>& columns_of(const std::vector<double>& phi,
                                        std::vector<double>& buffer) const {
    if (ranks_ == 1 || role_.empty()) return phi;
    extend(phi, buffer);
    return buffer;
  }
  /// iblank per stored point: 1 active, 0 hole, -1 interpolated.
  int iblank(std::size_t q) const {
    return role_.empty() ? 1 : role_[q] == 0 ? 1 : role_[q] == 2 ? 0 : -1;
  }
  /// Counts over all ranks.
  std::size_t receptors() const { return receptors_; }
  std::size_t orphans() const { return orphans_; }
  std::size_t holes() const { return holes_; }

 private:
  struct Row {
    std::size_t point = 0;
    std::vector<std::size_t> donors;
    std::vector<double> weights;
  };
  std::vector<char> role_, inner_;
  std::vector<Row> rows_;
  std::vector<long> row_of_;  ///< per stored point: index into rows_ (-1: none)
  std::size_t receptors_ = 0, orphans_ = 0, holes_ = 0;
  bool chained_ = false;  ///< some donor is itself interpolated (on any rank)
  std::size_t stored_ = 0;
  MPI_Comm comm_ = MPI_COMM_SELF;
  int ranks_ = 1;
  const Layout* layout_ = nullptr;  ///< the solver's, which outlives these rows
  /// The remote donors: what each rank sends and receives (MPI_Alltoallv), slots rank by rank.
  struct Remote {
    std::vector<long> unknown;  ///< per slot
    std::vector<int> recv_counts, recv_displs;
    std::vector<std::size_t> send;  ///< stored points whose values other ranks take
    std::vector<int> send_counts, send_displs;
  } remote_;
  /// The remote donors' values, slot by slot (collective).
  void fetch(const std::vector<double>& phi, std::vector<double>& far) const;
  /// phi at stored point or remote slot d.
  double value(const std::vector<double>& phi, const std::vector<double>& far,
               std::size_t d) const {
    return d < stored_ ? phi[d] : far[d - stored_];
  }
};

/// The overset views of a grid's blocks (Wall patches close bodies, Overset patches are outer
/// fringes), with the settings' priorities and groups; throws carena::Error for a priority or
/// group list of the wrong length.
std::vector<overset::BlockView> overset_views(const grid::Grid& grid,
                                              const OversetSettings& settings);

/// Whether some block has an Overset patch.
bool has_overset_patches(const grid::Grid& grid);

}  // namespace carena::flow
