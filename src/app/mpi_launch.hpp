// Joining the MPI run when carena was started by mpirun (OpenMPI's or a PMI launcher's size
// variable above 1): MPI is initialised through PETSc, carena::process_group() gets this rank,
// and ranks other than 0 log errors only (rank 0 speaks for the run).
#pragma once

namespace carena {

/// Returns the number of ranks (1 without a launcher).
int join_mpi_run_if_launched();

/// After an error on this rank: in an MPI run, MPI_Abort, so that ranks waiting in a collective
/// step do not wait for ever (an error may arise on one rank only, e.g. a block's missing
/// boundary condition); returns `code` on one process.
int end_mpi_run_on_error(int code);

}  // namespace carena
