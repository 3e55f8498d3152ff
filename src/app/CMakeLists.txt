carena_add_part(app cli.cpp cmd_docs.cpp cmd_grid.cpp cmd_run.cpp mpi_launch.cpp)
target_link_libraries(carena_app PUBLIC carena_core carena_flow CLI11::CLI11)
