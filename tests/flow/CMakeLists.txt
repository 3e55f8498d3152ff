# OpenMPI and PETSc keep allocations from MPI_Init/PetscInitialize to process exit (and unload
# their plugins, so LeakSanitizer cannot name them for a suppression); leak detection is off
# for the flow tests in sanitizer builds. AddressSanitizer's other checks stay on.
set(_flow_env "")
if(CARENA_SANITIZE)
  set(_flow_env "ASAN_OPTIONS=detect_leaks=0")
endif()
carena_add_gtest(test_flow LABELS unit SOURCES test_geometry.cpp test_solver_unit.cpp mms_solution.cpp
  test_scalar_positivity.cpp
  test_wall_loads.cpp test_open_boundaries.cpp test_moving_grid.cpp test_multiblock.cpp
  test_overset_flow.cpp test_frame_motion.cpp test_shared_matrix_solver.cpp test_sparse_rows.cpp
  PARTS core grid parallel io forces overset motion flow ENVIRONMENT ${_flow_env})
carena_add_gtest(test_flow_mms LABELS validation SOURCES test_mms.cpp mms_solution.cpp
  PARTS core grid parallel io forces overset motion flow TIMEOUT 900 COST 13)
carena_add_gtest(test_overset_mms LABELS validation SOURCES test_overset_mms.cpp mms_solution.cpp
  PARTS core grid parallel io forces overset motion flow TIMEOUT 1800 COST 45)
carena_add_gtest(test_flow_scalar LABELS validation SOURCES test_scalar_transport.cpp mms_solution.cpp
  PARTS core grid parallel io forces overset motion flow COST 12)
carena_add_gtest(test_flow_cavity LABELS validation SOURCES test_cavity.cpp
  PARTS core grid parallel io forces overset motion flow TIMEOUT 3600)

# The flow job on a generated O-grid (grid from [grid], k faces made periodic), end to end.
add_test(NAME flow.generated_ogrid_runs
  COMMAND carena run ${CMAKE_CURRENT_SOURCE_DIR}/cases/ogrid_smoke.toml
    --output ${PROJECT_BINARY_DIR}/test-output/ogrid_smoke --overwrite)
set_tests_properties(flow.generated_ogrid_runs PROPERTIES LABELS regression
  PASS_REGULAR_EXPRESSION "done in" ENVIRONMENT "${_flow_env}")

# Frames of the body hierarchy ([[flow.frame]]) against the same motions reached otherwise.
add_test(NAME flow.frames_move_grids_as_their_parents
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/frames.sh $<TARGET_FILE:carena>
    ${CMAKE_CURRENT_SOURCE_DIR}/cases ${PROJECT_BINARY_DIR}/test-output/frames)
set_tests_properties(flow.frames_move_grids_as_their_parents PROPERTIES LABELS regression COST 13
  TIMEOUT 300 PASS_REGULAR_EXPRESSION "frames match" ENVIRONMENT "${_flow_env}")
add_test(NAME flow.frame_on_a_missing_body_is_refused
  COMMAND carena run ${CMAKE_CURRENT_SOURCE_DIR}/cases/frame_twin_body.toml
    --output ${PROJECT_BINARY_DIR}/test-output/frame_on_a_missing_body_is_refused --overwrite
    --set flow.body.enabled=false)
set_tests_properties(flow.frame_on_a_missing_body_is_refused PROPERTIES LABELS unit
  PASS_REGULAR_EXPRESSION "flow.frame.parent': there is no \\[flow.body\\]"
  ENVIRONMENT "${_flow_env}")
add_test(NAME flow.frame_beside_a_motion_of_every_block_is_refused
  COMMAND carena run ${CMAKE_CURRENT_SOURCE_DIR}/cases/frame_orbit.toml
    --output ${PROJECT_BINARY_DIR}/test-output/frame_beside_a_motion_of_every_block_is_refused --overwrite
    "--set=flow.motion.velocity=[1.0, 0.0, 0.0]")
set_tests_properties(flow.frame_beside_a_motion_of_every_block_is_refused PROPERTIES LABELS unit
  PASS_REGULAR_EXPRESSION "flow.motion.blocks': the motion moves every block"
  ENVIRONMENT "${_flow_env}")
add_test(NAME flow.frame_block_moved_twice_is_refused
  COMMAND carena run ${CMAKE_CURRENT_SOURCE_DIR}/cases/frame_twin_body.toml
    --output ${PROJECT_BINARY_DIR}/test-output/frame_block_moved_twice_is_refused --overwrite
    "--set=flow.motion.blocks=[\"upper\", \"lower\"]")
set_tests_properties(flow.frame_block_moved_twice_is_refused PROPERTIES LABELS unit
  PASS_REGULAR_EXPRESSION "block 'lower' already moves with \\[flow.motion\\] or a frame"
  ENVIRONMENT "${_flow_env}")

# [flow.body] input errors name the key and what was expected (before any step runs).
foreach(_bad "free=[]|flow.body.free': no degree of freedom is free"
             "patches=[\"imin\"]|flow.body.patches': 'imin' is not a patch with a \\[\\[flow.boundary\\]\\] of kind wall"
             "added_mass=[0,-1,0,0,0,0]|flow.body.added_mass': an added mass must not be negative")
  string(REPLACE "|" ";" _pair "${_bad}")
  list(GET _pair 0 _set)
  list(GET _pair 1 _expect)
  string(REGEX REPLACE "[^a-z_]" "" _name "${_set}")
  add_test(NAME flow.body_input_error_${_name}
    COMMAND carena run ${CMAKE_CURRENT_SOURCE_DIR}/cases/restart_overset_body.toml
      --output ${PROJECT_BINARY_DIR}/test-output/body_input_error_${_name} --overwrite
      --set flow.body.${_set})
  set_tests_properties(flow.body_input_error_${_name} PROPERTIES LABELS unit WILL_FAIL FALSE
    PASS_REGULAR_EXPRESSION "${_expect}" ENVIRONMENT "${_flow_env}")
endforeach()
add_test(NAME flow.body_needs_a_fixed_time_step
  COMMAND carena run ${CMAKE_CURRENT_SOURCE_DIR}/cases/restart_overset_body.toml
    --output ${PROJECT_BINARY_DIR}/test-output/body_needs_a_fixed_time_step --overwrite --set flow.cfl=0.5)
set_tests_properties(flow.body_needs_a_fixed_time_step PROPERTIES LABELS unit
  PASS_REGULAR_EXPRESSION "flow.cfl': a body moved by the flow needs a fixed dt"
  ENVIRONMENT "${_flow_env}")
add_test(NAME flow.body_carrying_far_fields_is_refused
  COMMAND carena run ${CMAKE_CURRENT_SOURCE_DIR}/cases/restart_overset_body.toml
    --output ${PROJECT_BINARY_DIR}/test-output/body_carrying_far_fields_is_refused --overwrite
    "--set=flow.motion.blocks=[\"cylinder\", \"background\"]")
set_tests_properties(flow.body_carrying_far_fields_is_refused PROPERTIES LABELS unit
  PASS_REGULAR_EXPRESSION "carries every block, far field 'imin' included"
  ENVIRONMENT "${_flow_env}")
add_test(NAME flow.body_and_prescribed_motion_exclude_each_other
  COMMAND carena run ${CMAKE_CURRENT_SOURCE_DIR}/cases/restart_overset_body.toml
    --output ${PROJECT_BINARY_DIR}/test-output/body_and_prescribed_motion_exclude_each_other --overwrite
    --set flow.motion.velocity=[1,0,0])
set_tests_properties(flow.body_and_prescribed_motion_exclude_each_other PROPERTIES LABELS unit
  PASS_REGULAR_EXPRESSION "flow.motion.velocity': a prescribed motion and \\[flow.body\\] exclude each other"
  ENVIRONMENT "${_flow_env}")

# [flow.forces] drag and lift directions: both or neither, normal to each other (the errors come
# from reading the case, before the grid is made).
add_test(NAME flow.lift_direction_without_drag_direction_is_refused
  COMMAND carena run ${PROJECT_SOURCE_DIR}/cases/naca0012_a0.toml
    --output ${PROJECT_BINARY_DIR}/test-output/lift_direction_without_drag_direction --overwrite
    "--set=flow.forces.drag_direction=[0.0, 0.0, 0.0]")
set_tests_properties(flow.lift_direction_without_drag_direction_is_refused PROPERTIES LABELS unit
  PASS_REGULAR_EXPRESSION "flow.forces.drag_direction': drag_direction and lift_direction go together"
  ENVIRONMENT "${_flow_env}")
add_test(NAME flow.lift_direction_not_normal_to_drag_is_refused
  COMMAND carena run ${PROJECT_SOURCE_DIR}/cases/naca0012_a0.toml
    --output ${PROJECT_BINARY_DIR}/test-output/lift_direction_not_normal_to_drag --overwrite
    "--set=flow.forces.lift_direction=[1.0, 1.0, 0.0]")
set_tests_properties(flow.lift_direction_not_normal_to_drag_is_refused PROPERTIES LABELS unit
  PASS_REGULAR_EXPRESSION "flow.forces.lift_direction': must be normal to drag_direction"
  ENVIRONMENT "${_flow_env}")

# Cylinder at Re 100 end to end (cases/cylinder_re100*.toml); the full form runs five grids
# and steps plus the towed twin (about an hour on one core).
carena_add_gtest(test_flow_cylinder LABELS validation SOURCES test_cylinder.cpp
  PARTS core grid parallel io forces overset motion flow TIMEOUT 7200 ENVIRONMENT ${_flow_env} COST 28)

# Cylinder at Re 100 on overset grids (two and three levels) against the single O-grid; the
# full form runs the shipped cases, the towed shedding one among them (about an hour on one
# core).
# A body moved by the flow ([flow.body]) against the unsteady Stokes theory (about 15 s short).
carena_add_gtest(test_body_motion LABELS validation SOURCES test_body_motion.cpp
  PARTS core grid parallel io forces overset motion flow TIMEOUT 1800 ENVIRONMENT ${_flow_env} COST 8)

carena_add_gtest(test_overset_cylinder LABELS validation SOURCES test_overset_cylinder.cpp
  PARTS core grid parallel io forces overset motion flow TIMEOUT 7200 ENVIRONMENT ${_flow_env} COST 45)

# Checkpoint, SIGKILL and --resume of the flow job through the carena executable.
carena_add_gtest(test_flow_restart LABELS regression SOURCES test_flow_restart.cpp
  PARTS core grid io TIMEOUT 600 ENVIRONMENT ${_flow_env} COST 15)
target_compile_definitions(test_flow_restart PRIVATE CARENA_EXECUTABLE="$<TARGET_FILE:carena>")
add_dependencies(test_flow_restart carena)
