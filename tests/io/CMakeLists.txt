carena_add_gtest(test_io LABELS unit SOURCES test_plot3d.cpp test_plot3d_malformed.cpp
  test_vtk_writer.cpp PARTS core grid io)

# The VTK output read back by an independent reader: io_vtk_sample writes a sample series, then
# check_vtk_output.py reads it with VTK's own XML readers (Debian's python3-vtk9); it is skipped
# only when VTK for Python is not importable.
add_executable(io_vtk_sample vtk_sample.cpp)
target_link_libraries(io_vtk_sample PRIVATE carena_core carena_grid carena_io)
carena_set_warnings(io_vtk_sample)
carena_use_pch(io_vtk_sample)
add_dependencies(unit-tests io_vtk_sample)
set(_sample ${CMAKE_CURRENT_BINARY_DIR}/vtk_sample)
add_test(NAME io.vtk_sample.write COMMAND io_vtk_sample ${_sample})
set_tests_properties(io.vtk_sample.write PROPERTIES LABELS unit FIXTURES_SETUP io_vtk_sample)
add_test(NAME io.vtk_sample.read_back
  COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/check_vtk_output.py ${_sample})
set_tests_properties(io.vtk_sample.read_back PROPERTIES LABELS unit
  FIXTURES_REQUIRED io_vtk_sample SKIP_RETURN_CODE 77 TIMEOUT 120)

# Our Plot3D files read by VTK's own Plot3D reader (vtkMultiBlockPLOT3DReader), every variant.
add_executable(io_plot3d_sample plot3d_sample.cpp)
target_link_libraries(io_plot3d_sample PRIVATE carena_core carena_grid carena_io)
carena_set_warnings(io_plot3d_sample)
carena_use_pch(io_plot3d_sample)
add_dependencies(unit-tests io_plot3d_sample)
set(_p3d ${CMAKE_CURRENT_BINARY_DIR}/plot3d_sample)
add_test(NAME io.plot3d_sample.write COMMAND io_plot3d_sample ${_p3d})
set_tests_properties(io.plot3d_sample.write PROPERTIES LABELS unit FIXTURES_SETUP io_plot3d_sample)
add_test(NAME io.plot3d_sample.read_by_vtk
  COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/check_plot3d_vtk.py ${_p3d})
set_tests_properties(io.plot3d_sample.read_by_vtk PROPERTIES LABELS unit
  FIXTURES_REQUIRED io_plot3d_sample SKIP_RETURN_CODE 77 TIMEOUT 120)

# Checkpoint/restart (HDF5): round trips, keep-last-N, corrupt files, writers killed by SIGKILL.
carena_add_gtest(test_checkpoint LABELS unit SOURCES test_checkpoint.cpp
  test_checkpoint_folder.cpp PARTS core grid io)

# A flow run on overset grids (the fixed cylinder's start, two steps), its VTK output read back
# with VTK's own readers: iblank against the exported receptors and orphans, holes hidden.
set(_overset_vtk ${PROJECT_BINARY_DIR}/test-output/overset_vtk)
add_test(NAME io.overset_vtk.run
  COMMAND $<TARGET_FILE:carena> run ${PROJECT_SOURCE_DIR}/tests/flow/cases/overset_cylinder_start_short.toml
    -o ${_overset_vtk} --overwrite --set flow.t_end=0.1 --set "flow.forces.average_from=\"0 s\"")
set_tests_properties(io.overset_vtk.run PROPERTIES LABELS regression FIXTURES_SETUP io_overset_vtk
  TIMEOUT 120)
add_test(NAME io.overset_vtk.read_back
  COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/check_overset_vtk.py ${_overset_vtk})
set_tests_properties(io.overset_vtk.read_back PROPERTIES LABELS regression
  FIXTURES_REQUIRED io_overset_vtk SKIP_RETURN_CODE 77 TIMEOUT 120)
