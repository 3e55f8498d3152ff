carena_add_gtest(test_parallel LABELS unit SOURCES test_halo.cpp test_decompose.cpp PARTS core grid parallel)

# The flow solver over two MPI ranks against one process (mpirun -np 2; regression label, so
# the sanitizer run of the unit tests leaves MPI out). CI runs as root: OpenMPI needs leave.
find_package(MPI REQUIRED COMPONENTS C)
add_executable(test_mpi_flow test_mpi_flow.cpp ../flow/mms_solution.cpp)
target_link_libraries(test_mpi_flow PRIVATE carena_core carena_grid carena_parallel carena_io
  carena_forces carena_motion carena_flow carena_overset carena_turbulence GTest::gtest GTest::gtest_main Threads::Threads)
target_include_directories(test_mpi_flow PRIVATE ${PROJECT_SOURCE_DIR}/tests)
carena_set_warnings(test_mpi_flow)
carena_use_pch(test_mpi_flow TEST)
add_test(NAME parallel.flow_on_two_ranks
  COMMAND ${MPIEXEC_EXECUTABLE} ${MPIEXEC_NUMPROC_FLAG} 2 --oversubscribe
    $<TARGET_FILE:test_mpi_flow>)
set_tests_properties(parallel.flow_on_two_ranks PROPERTIES LABELS regression TIMEOUT 300 COST 6
  ENVIRONMENT "OMPI_ALLOW_RUN_AS_ROOT=1;OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1;OMPI_MCA_rmaps_base_oversubscribe=1"
  FAIL_REGULAR_EXPRESSION "FAILED|Skipped|SKIPPED")

# `carena run` on 1 rank against `mpirun -np 2 carena run` on 4 blocks (the cavity).
add_test(NAME parallel.cavity_job_on_two_ranks
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/two_ranks_match.sh $<TARGET_FILE:carena>
    ${MPIEXEC_EXECUTABLE} ${PROJECT_SOURCE_DIR}/cases/cavity_re100.toml
    ${PROJECT_BINARY_DIR}/test-output/cavity_two_ranks)
set_tests_properties(parallel.cavity_job_on_two_ranks PROPERTIES LABELS regression TIMEOUT 300 COST 12
  ENVIRONMENT "OMPI_ALLOW_RUN_AS_ROOT=1;OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1")

# The SST flat plate: `carena run` on 1 rank against `mpirun -np 2 carena run`.
add_test(NAME parallel.sst_plate_on_two_ranks
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/two_ranks_sst.sh $<TARGET_FILE:carena>
    ${MPIEXEC_EXECUTABLE} ${PROJECT_SOURCE_DIR}/cases/flatplate_sst.toml
    ${PROJECT_BINARY_DIR}/test-output/sst_two_ranks)
set_tests_properties(parallel.sst_plate_on_two_ranks PROPERTIES LABELS regression TIMEOUT 300 COST 7
  ENVIRONMENT "OMPI_ALLOW_RUN_AS_ROOT=1;OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1"
  PASS_REGULAR_EXPRESSION "match")

# The NACA 0012 C-grid (its wake cut an interface of the block with itself) cut for 2 ranks.
add_test(NAME parallel.cgrid_foil_on_two_ranks
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/two_ranks_cgrid.sh $<TARGET_FILE:carena>
    ${MPIEXEC_EXECUTABLE} ${PROJECT_SOURCE_DIR}/cases/naca0012_a0.toml
    ${PROJECT_BINARY_DIR}/test-output/cgrid_two_ranks)
set_tests_properties(parallel.cgrid_foil_on_two_ranks PROPERTIES LABELS regression TIMEOUT 300 COST 10
  ENVIRONMENT "OMPI_ALLOW_RUN_AS_ROOT=1;OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1"
  PASS_REGULAR_EXPRESSION "match")

# The towed overset cylinder: `carena run` on 1 rank against `mpirun -np 2 carena run` (the
# background cut for the ranks), and a resumed 2-rank run.
add_test(NAME parallel.overset_job_on_two_ranks
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/two_ranks_overset.sh $<TARGET_FILE:carena>
    ${MPIEXEC_EXECUTABLE} ${PROJECT_SOURCE_DIR}/tests/flow/cases/restart_overset_towed.toml
    ${PROJECT_BINARY_DIR}/test-output/overset_two_ranks)
set_tests_properties(parallel.overset_job_on_two_ranks PROPERTIES LABELS regression TIMEOUT 300 COST 32
  ENVIRONMENT "OMPI_ALLOW_RUN_AS_ROOT=1;OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1"
  PASS_REGULAR_EXPRESSION "match")

# SST on overset grids (cases/flatplate_sst_overset.toml): 1 rank against 2, the blocks cut.
add_test(NAME parallel.sst_overset_plate_on_two_ranks
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/two_ranks_sst.sh $<TARGET_FILE:carena>
    ${MPIEXEC_EXECUTABLE} ${PROJECT_SOURCE_DIR}/cases/flatplate_sst_overset.toml
    ${PROJECT_BINARY_DIR}/test-output/sst_overset_two_ranks as-is)
set_tests_properties(parallel.sst_overset_plate_on_two_ranks PROPERTIES LABELS regression TIMEOUT 300 COST 28
  ENVIRONMENT "OMPI_ALLOW_RUN_AS_ROOT=1;OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1"
  PASS_REGULAR_EXPRESSION "match")
