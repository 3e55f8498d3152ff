// Lagged assembly, as REX runs Suggar++: the connectivity for the next iteration is computed in
// its own std::thread from the last known block positions while the caller (the flow solver)
// works. start() copies the coordinates, so the caller may move its grids at once; wait()
// joins and returns the connectivity (rethrowing any error of the assembly).
#pragma once

#include <exception>
#include <thread>
#include <vector>

#include "overset/assembler.hpp"

namespace carena::overset {

class LaggedAssembler {
 public:
  explicit LaggedAssembler(AssemblyOptions options = {});
  /// Starts from a copy of `assembler`, its caches included: the group connectivity it cached
  /// (from the positions of its first call) is then the same in both, so the lagged and the
  /// direct assembly agree bit for bit for bodies of several blocks too.
  explicit LaggedAssembler(const Assembler& assembler);
  ~LaggedAssembler();
  LaggedAssembler(const LaggedAssembler&) = delete;
  LaggedAssembler& operator=(const LaggedAssembler&) = delete;

  /// Starts assembling the blocks at these positions. Throws carena::Error if one is running.
  void start(const std::vector<BlockView>& positions);
  /// True between start() and wait().
  bool pending() const { return thread_.joinable(); }
  /// Waits for the assembly started last and returns it.
  Connectivity wait();

 private:
  struct Snapshot {
    std::vector<double> x, y, z;
    std::vector<int> iblank;
  };
  Assembler assembler_;
  std::vector<Snapshot> snapshots_;
  std::vector<BlockView> views_;
  std::thread thread_;
  Connectivity result_;
  std::exception_ptr error_;
};

}  // namespace carena::overset
