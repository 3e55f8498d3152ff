#include "app/mpi_launch.hpp"

#include <mpi.h>

#include <cstdlib>
#include <string>

#include "core/log.hpp"
#include "core/process.hpp"
#include "flow/petsc_session.hpp"

namespace carena {

namespace {
int launched_size() {
  for (const char* name : {"OMPI_COMM_WORLD_SIZE", "PMI_SIZE", "PMIX_SIZE"}) {
    if (const char* v = std::getenv(name)) return std::atoi(v);
  }
  return 1;
}
}  // namespace

int join_mpi_run_if_launched() {
  if (launched_size() <= 1) return 1;
  flow::PetscSession::ensure();
  ProcessGroup& g = process_group();
  MPI_Comm_rank(MPI_COMM_WORLD, &g.rank);
  MPI_Comm_size(MPI_COMM_WORLD, &g.size);
  g.broadcast = [](const std::string& text, int root) {
    std::string out = text;
    long n = static_cast<long>(out.size());
    MPI_Bcast(&n, 1, MPI_LONG, root, MPI_COMM_WORLD);
    out.resize(static_cast<std::size_t>(n));
    MPI_Bcast(out.data(), static_cast<int>(n), MPI_CHAR, root, MPI_COMM_WORLD);
    return out;
  };
  if (g.rank != 0) set_log_level("error");
  return g.size;
}

int end_mpi_run_on_error(int code) {
  if (process_group().size > 1) MPI_Abort(MPI_COMM_WORLD, code);
  return code;
}

}  // namespace carena
