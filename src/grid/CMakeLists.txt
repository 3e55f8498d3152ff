carena_add_part(grid block.cpp metrics.cpp quality.cpp distribution.cpp box.cpp extrude.cpp
  ogrid.cpp plate.cpp annulus.cpp naca.cpp foil_grid.cpp grid_case.cpp interfaces.cpp split.cpp)
target_link_libraries(carena_grid PUBLIC carena_core)
