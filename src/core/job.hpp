// A job is what `carena run` does with a case: [case] job names it (MMG maneuver, propeller open
// water, grid generation, flow solution, ...). Jobs register themselves in JobRegistry.
#pragma once

#include <filesystem>

#include "core/registry.hpp"

namespace carena {

class Case;
class Summary;
class Timers;

struct RunContext {
  std::filesystem::path output;  ///< the run's output folder (exists, and is the job's own)
  bool resume = false;           ///< continue from the last checkpoint in `output`
  Summary& summary;              ///< headline results for summary.json
  Timers& timers;                ///< named, timed stages
  /// This process writes the run's files (rank 0 of an MPI run; always on one process). The
  /// others run the same job, taking part in its collective steps, and write nothing.
  bool writer = true;
};

class Job {
 public:
  static constexpr const char* registry_kind = "job";
  virtual ~Job() = default;
  /// Reads every key the job uses and builds its objects, writing nothing: `carena check` runs
  /// this alone, then prints the effective configuration.
  virtual void setup(Case& config) = 0;
  /// Runs the job, writing results under ctx.output.
  virtual void run(RunContext& ctx) = 0;
};

using JobRegistry = Registry<Job>;

}  // namespace carena
