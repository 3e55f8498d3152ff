// The overset grid assembler (domain connectivity, the part Suggar++ plays for REX): explicit
// hole cutting by the bodies' walls, donor search, implicit hole cutting with donor quality,
// orphans, and the Connectivity a solver consumes. Fed with non-owning BlockViews, so it runs
// alone. An Assembler object keeps caches between calls (warm-start donors, the search within
// rigid groups), so reuse one object for a moving grid system. MPI is not handled here: all
// blocks live in one process.
#pragma once

#include <vector>

#include "overset/block_view.hpp"
#include "overset/connectivity.hpp"
#include "overset/donor_search.hpp"

namespace carena::overset {

struct AssemblyOptions {
  /// Receptor layers next to each outer boundary and hole, and the width of the fringe around
  /// active points (the flow solver needs 2, and 3 with fourth-order convection).
  int fringe_depth = 2;
  /// Index layers next to a block's walls that an equal-priority grid cannot take over.
  int wall_layers = 4;
  /// One cell in stride^3 seeds the search tree of each block.
  int search_stride = 4;
  bool warm_start = true;
  bool reuse_group_connectivity = true;
  int max_iterations = 50;
};

class Assembler {
 public:
  explicit Assembler(AssemblyOptions options = {});
  const AssemblyOptions& options() const { return options_; }
  /// Assembles the blocks at their current positions. Throws carena::Error for bad views.
  Connectivity assemble(const std::vector<BlockView>& blocks);
  /// Forgets warm-start donors and group caches.
  void reset() { search_.reset(); }

 private:
  AssemblyOptions options_;
  DonorSearch search_;
};

}  // namespace carena::overset
