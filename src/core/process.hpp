// The processes of a run: this one's rank among them, and the few collective operations the
// core needs (rank 0 chooses the output folder; only rank 0 writes the run's files). One process
// by default; the app installs MPI's when carena runs under mpirun (src/app/cli.cpp).
#pragma once

#include <functional>
#include <string>

namespace carena {

struct ProcessGroup {
  int rank = 0;
  int size = 1;
  /// Rank `root`'s text on every rank (the identity on one process).
  std::function<std::string(const std::string& text, int root)> broadcast;
  /// Whether this process writes the run's files (rank 0).
  bool writer() const { return rank == 0; }
  std::string share(const std::string& text, int root = 0) const {
    return size > 1 && broadcast ? broadcast(text, root) : text;
  }
};

/// The run's process group (one process until the app installs another).
ProcessGroup& process_group();

}  // namespace carena
