# Turbulence models and what they need from the grid (docs/turbulence.md): the wall distance.
carena_add_part(turbulence wall_distance.cpp sst.cpp ddes.cpp)
target_link_libraries(carena_turbulence PUBLIC carena_core carena_grid carena_flow carena_overset)
