// The flow job's overset parts (docs/overset.md): the case's overset ranks and moving blocks,
// and what it reports: the connectivity (log summary, orphan report, receptors.csv and
// orphans.csv, counts in summary.json) and the inner fringes' mass imbalance over the run.
#pragma once

#include <array>
#include <string>
#include <vector>

#include "core/job.hpp"
#include "core/summary.hpp"
#include "flow/flow_config.hpp"
#include "flow/flow_solver.hpp"

namespace carena {
class Case;
}

namespace carena::flow {

/// The [[grid.component]] priorities and groups (a generated overset system) and the indices of
/// [flow.motion] blocks into `spec.settings`; refuses turbulence on overset grids. Throws
/// carena::InputError naming the key.
void read_overset_case(Case& config, const grid::Grid& grid, FlowCaseSpec& spec);

/// Logs the connectivity's per-block counts and its orphans (a warning), writes its CSV lists
/// into <output>/overset when `write_csv`, and puts the counts into summary.json.
void report_connectivity(const FlowSolver& solver, RunContext& ctx, bool write_csv);

/// Under mpirun: a grid's blocks cut so that `ranks` ranks balance (parallel::balancing_cuts;
/// blocks joined by interfaces are cut with their interfaces, except in an overset grid, where
/// they stay whole) and the moving blocks renumbered onto their pieces. For an overset grid
/// (`overset`) the uncut grid and the pieces' origins go into `dist`: the assembly keeps working on
/// the uncut grid. Logs what it cut; leaves everything as it is when the blocks balance already.
void cut_for_ranks(grid::Grid& grid, FlowSettings& settings, int ranks, Distribution& dist,
                   bool overset);
/// A grid of one block (not overset) under mpirun: the block cut into one part per rank along
/// its longest direction that is not periodic; the motions that moved it move every part.
void cut_lone_block_for_ranks(grid::Grid& grid, FlowSettings& settings, int ranks);

/// What a checkpoint's fields depend on beyond the flow settings: the overset settings, the
/// blocks' ranks and groups, the moving blocks and the blocks' positions as built.
std::string overset_state_text(const FlowSettings& settings, const grid::Grid& grid);

/// The velocity at the start of a step, to measure its change over the step.
struct StepStart {
  std::array<std::vector<double>, 3> u;
  std::vector<char> hole;  ///< overset: the points that were holes (empty otherwise)
  void take(const FlowSolver& solver);
  /// max |u - u_start| over the points that are not holes now and were not at the start
  /// (a point a moving body uncovered jumps from rest to the flow), over all ranks.
  double change(const FlowSolver& solver) const;
};

/// The fringe mass imbalance of every step (StepReport::fringe_imbalance).
class FringeHistory {
 public:
  void add(const StepReport& r);
  /// fringe_imbalance_max, _mean and _uncorrected_max into summary.json, the points a moving
  /// body uncovered and the steps assembled lagged or directly.
  void report(Summary& summary, const FlowSolver& solver) const;

 private:
  double max_ = 0.0, sum_ = 0.0, max_uncorrected_ = 0.0;
  long steps_ = 0;
};

}  // namespace carena::flow
