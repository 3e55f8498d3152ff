// The wall-force history of a flow run ([flow.forces]) and what is reported from it: a row of
// forces.csv per evaluation, the summary's forces, moments and coefficients (last and mean over
// the averaging window), the wall distribution, the shedding analysis and forces.png.
#pragma once

#include <Eigen/Core>
#include <cstddef>
#include <vector>

#include "core/job.hpp"
#include "flow/flow_config.hpp"
#include "forces/surface_loads.hpp"

namespace carena::io {
class Checkpoint;
class CsvWriter;
}  // namespace carena::io
namespace carena::grid {
struct Grid;
}

namespace carena::flow {

class FlowSolver;
struct StepReport;

class ForceHistory {
 public:
  explicit ForceHistory(const ForcesSpec& spec) : spec_(&spec) {}

  /// Evaluates the loads and appends them. Collective (the loads are summed over the ranks);
  /// `csv` is null on ranks that write no files.
  void record(const FlowSolver& solver, const grid::Grid& grid, io::CsvWriter* csv,
              const StepReport& r);
  /// The summary's figures, the wall distribution and forces.png (files where ctx.writer).
  /// Collective.
  void report(RunContext& ctx, const FlowSolver& solver, const grid::Grid& grid) const;

  /// The evaluation times and forces so far, in a checkpoint (job/force_t, job/force_f).
  void save(io::Checkpoint& checkpoint) const;
  void restore(const io::Checkpoint& checkpoint);

 private:
  /// Force coefficient scale rho V^2 A / 2 (0 without a reference area).
  double scale() const;
  /// First sample of the averaging window: from [flow.forces] average_from, or the second half
  /// of the simulated time spanned by the force history.
  std::size_t window_start() const;
  /// The pressure and skin-friction coefficients along the walls (wall_distribution.csv, a
  /// plot), and the skin friction at the chosen stations. Collective.
  void report_wall_distribution(RunContext& ctx, const FlowSolver& solver,
                                const grid::Grid& grid) const;
  /// Periodic shedding over the averaging window (the transient left out).
  void report_shedding(RunContext& ctx, double q) const;

  const ForcesSpec* spec_;
  std::vector<double> t_;
  std::vector<Eigen::Vector3d> f_;
  forces::Loads last_;
};

}  // namespace carena::flow
