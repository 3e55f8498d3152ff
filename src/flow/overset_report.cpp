#include "flow/overset_report.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <memory>

#include "core/case.hpp"
#include "core/log.hpp"
#include "grid/grid_case.hpp"
#include "grid/split.hpp"
#include "parallel/decompose.hpp"

namespace carena::flow {

void read_overset_case(Case& config, const grid::Grid& grid, FlowCaseSpec& spec) {
  if (spec.from_generator && grid::read_grid_spec(config).type == "overset") {
    const grid::GridSpec gs = grid::read_grid_spec(config);
    spec.settings.overset.priority = gs.priority;
    spec.settings.overset.group = gs.group;
  }
  for (const std::string& name : spec.moving_blocks) {
    int found = -1;
    for (std::size_t b = 0; b < grid.blocks.size(); ++b)
      if (grid.blocks[b].name() == name) found = static_cast<int>(b);
    if (found < 0)
      config.section("flow.motion").fail("blocks", "the grid has no block '" + name + "'");
    spec.settings.moving_blocks.push_back(found);
  }
}

void report_connectivity(const FlowSolver& solver, RunContext& ctx, bool write_csv) {
  const overset::Connectivity& con = solver.connectivity();
  const OversetRows& rows = solver.overset();
  if (!ctx.writer) return;
  log().info("overset connectivity ({:.3f} s):\n{}", con.stats.seconds_total, con.summary());
  if (!con.orphans.empty()) {
    log().warn("{} orphan point(s) take the mean of their active neighbours; see {}",
               con.orphans.size(), (ctx.output / "overset" / "orphans.csv").string());
  }
  if (write_csv) con.write_csv(ctx.output / "overset");
  ctx.summary.set("overset_receptors", static_cast<double>(rows.receptors()), "-",
                  "fringe points interpolated from donor cells");
  ctx.summary.set("overset_orphans", static_cast<double>(rows.orphans()), "-",
                  "fringe points without a donor (averaged from active neighbours)");
  ctx.summary.set("overset_fringe_regions", static_cast<double>(solver.fringe_regions()), "-",
                  "regions the inner fringes enclose, each balanced by itself");
  ctx.summary.set("overset_holes", static_cast<double>(rows.holes()), "-",
                  "points cut out (inside bodies or not needed)");
  ctx.summary.set("overset_assembly_seconds", con.stats.seconds_total, "s",
                  "wall time of the domain connectivity");
}

void cut_for_ranks(grid::Grid& grid, FlowSettings& settings, int ranks, Distribution& dist,
                   bool overset) {
  // Overset grids keep their blocks with interfaces (a C-grid's wake cut, a multi-block body)
  // whole: no test holds the overset rows on such pieces yet.
  const auto parts = parallel::balancing_cuts(grid, ranks, 1.1, !overset);
  std::string cuts;
  for (std::size_t b = 0; b < parts.size(); ++b) {
    if (parts[b] == std::array<int, 3>{1, 1, 1}) continue;
    cuts += fmt::format("{}'{}' into {} x {} x {}", cuts.empty() ? "" : ", ", grid.blocks[b].name(),
                        parts[b][0], parts[b][1], parts[b][2]);
  }
  if (cuts.empty()) return;
  auto uncut = std::make_shared<const grid::Grid>(grid);
  std::vector<grid::BlockOrigin> origin;
  grid = grid::split_grid(*uncut, parts, &origin);
  std::vector<int> moving;
  for (std::size_t gb = 0; gb < origin.size(); ++gb) {
    const auto& m = settings.moving_blocks;
    if (std::find(m.begin(), m.end(), origin[gb].block) != m.end())
      moving.push_back(static_cast<int>(gb));
  }
  settings.moving_blocks = moving;
  for (FlowSettings::BlockMotion& more : settings.more_motions) {
    std::vector<int> pieces;
    for (std::size_t gb = 0; gb < origin.size(); ++gb) {
      if (std::find(more.blocks.begin(), more.blocks.end(), origin[gb].block) != more.blocks.end())
        pieces.push_back(static_cast<int>(gb));
    }
    more.blocks = pieces;
  }
  if (!overset) {
    log().info("blocks cut for {} ranks: {} ({} blocks, {} before)", ranks, cuts,
               grid.blocks.size(), uncut->blocks.size());
    return;
  }
  dist.uncut = std::move(uncut);
  dist.origin = std::move(origin);
  log().info(
      "overset blocks cut for {} ranks: {} ({} blocks; the assembly works on the {} "
      "uncut ones)",
      ranks, cuts, grid.blocks.size(), dist.uncut->blocks.size());
}

void cut_lone_block_for_ranks(grid::Grid& grid, FlowSettings& settings, int ranks) {
  const grid::Block& b = grid.blocks.at(0);
  const int longest = parallel::cut_direction(b);
  if (longest < 0) {
    throw Error(
        "flow: the block is periodic in every direction; flow.grid.split cannot "
        "cut it for the ranks");
  }
  std::array<int, 3> parts{1, 1, 1};
  parts[static_cast<std::size_t>(longest)] = ranks;
  grid = grid::split_block(b, parts);
  // the lone block's motions go to all its pieces
  const auto pieces = [&grid](std::vector<int>& blocks) {
    if (blocks.empty()) return;
    blocks.clear();
    for (std::size_t gb = 0; gb < grid.blocks.size(); ++gb) blocks.push_back(static_cast<int>(gb));
  };
  pieces(settings.moving_blocks);
  for (auto& more : settings.more_motions) pieces(more.blocks);
}

std::string overset_state_text(const FlowSettings& f, const grid::Grid& grid) {
  const OversetSettings& o = f.overset;
  std::string text = fmt::format(" overset {} {} {}", o.assembly.fringe_depth,
                                 o.assembly.wall_layers, o.conservative);
  for (const int v : o.priority) text += fmt::format(" p{}", v);
  for (const int v : o.group) text += fmt::format(" g{}", v);
  for (const int v : f.moving_blocks) text += fmt::format(" m{}", v);
  double sum = 0.0;  // the blocks' positions as built
  for (const auto& b : grid.blocks) {
    for (int c = 0; c < 3; ++c)
      for (const double x : b.coord(c)) sum += x * (1.0 + 0.1 * c);
  }
  return text + fmt::format(" x{:.12e}", sum);
}

void StepStart::take(const FlowSolver& solver) {
  for (std::size_t c = 0; c < 3; ++c) u[c] = solver.velocity()[c];
  hole.clear();
  if (!solver.overset().any()) return;
  hole.resize(solver.layout().size());
  for (std::size_t q = 0; q < hole.size(); ++q)
    hole[q] = solver.overset().role(q) == OversetRole::Hole ? 1 : 0;
}

double StepStart::change(const FlowSolver& solver) const {
  double change = 0.0;
  for (std::size_t q = 0; q < u[0].size(); ++q) {
    if (!hole.empty() && (hole[q] != 0 || solver.overset().role(q) == OversetRole::Hole)) continue;
    for (std::size_t c = 0; c < 3; ++c)
      change = std::max(change, std::abs(solver.velocity()[c][q] - u[c][q]));
  }
  return solver.layout().max(change);  // every rank takes the same decisions
}

void FringeHistory::add(const StepReport& r) {
  max_ = std::max(max_, r.fringe_imbalance);
  max_uncorrected_ = std::max(max_uncorrected_, r.fringe_imbalance_uncorrected);
  sum_ += r.fringe_imbalance;
  ++steps_;
}

void FringeHistory::report(Summary& summary, const FlowSolver& solver) const {
  summary.set("overset_uncovered_points", static_cast<double>(solver.uncovered_points()), "-",
              "holes a moving body left behind that became fringe or active points, all steps");
  if (solver.lagged_assemblies() + solver.direct_assemblies() > 0) {
    summary.set("overset_lagged_assemblies", static_cast<double>(solver.lagged_assemblies()), "-",
                "steps whose connectivity the lagged assembly had ready");
    summary.set("overset_direct_assemblies", static_cast<double>(solver.direct_assemblies()), "-",
                "connectivities assembled in the step (start, restart, unforeseen dt, a "
                "refused forecast)");
    summary.set("overset_lagged_refused", static_cast<double>(solver.lagged_refused()), "-",
                "lagged assemblies for a forecast pose (a body moved by the flow) refused: too "
                "far from the pose the step had, a receptor out of its donor block or in a "
                "donor cell it may not take");
  }
  summary.set("fringe_imbalance_max", max_, "-",
              "largest net mass flux through the inner fringes over their through-flow, as the "
              "continuity equations see it");
  summary.set("fringe_imbalance_mean", steps_ > 0 ? sum_ / static_cast<double>(steps_) : 0.0, "-",
              "its mean over the steps");
  summary.set("fringe_imbalance_uncorrected_max", max_uncorrected_, "-",
              "the largest imbalance of the interpolated fluxes before the conservative "
              "correction (equal to fringe_imbalance_max without it)");
}

}  // namespace carena::flow
