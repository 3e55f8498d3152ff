carena_add_part(parallel halo.cpp decompose.cpp)
target_link_libraries(carena_parallel PUBLIC carena_core carena_grid)
