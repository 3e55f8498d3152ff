# The incompressible Navier-Stokes solver (docs/numerics.md). Linear systems through PETSc KSP.
pkg_check_modules(PETSC REQUIRED IMPORTED_TARGET PETSc)
find_package(MPI REQUIRED COMPONENTS C)
carena_add_part(flow
  layout.cpp geometry.cpp boundary.cpp sparse_rows.cpp linear_solver.cpp shared_matrix_solver.cpp shared_matrix_pattern.cpp petsc_session.cpp
  transport_stencil.cpp scalar_transport.cpp
  momentum.cpp projection.cpp projection_boundary.cpp projection_fringe.cpp flow_solver.cpp flow_solver_momentum.cpp flow_solver_checkpoint.cpp flow_solver_piso.cpp flow_solver_overset.cpp flow_solver_motion.cpp box_grid.cpp flow_config.cpp
  body_coupling.cpp body_config.cpp body_history.cpp frame_motion.cpp cavity_check.cpp wall_loads.cpp wall_distribution.cpp overset_rows.cpp overset_report.cpp force_history.cpp flow_job.cpp)
target_link_libraries(carena_flow PUBLIC carena_core carena_grid carena_parallel carena_io carena_forces carena_overset carena_motion PkgConfig::PETSC MPI::MPI_C)
# The C API only (no MPI C++ bindings wherever flow headers, which include mpi.h, are used).
target_compile_definitions(carena_flow PUBLIC OMPI_SKIP_MPICXX=1 MPICH_SKIP_MPICXX=1)
