# -O1 in Debug (below): the shared precompiled header is built at -O0 (cmake/pch.cmake).
set(CARENA_OWN_PCH ON)
carena_add_part(overset block_view.cpp trilinear.cpp point_tree.cpp cell_locator.cpp
  triangle_tree.cpp wall_surface.cpp hole_cutter.cpp donor_search.cpp classifier.cpp
  connectivity.cpp assembler.cpp lagged_assembler.cpp reweight.cpp surface_weights.cpp)
target_link_libraries(carena_overset PUBLIC carena_core carena_grid carena_io nanoflann::nanoflann
  Threads::Threads)
# Eigen's fixed-size algebra runs some 100 times slower unoptimised, which would make the
# sanitizer (Debug) test run take minutes; -O1 is the level AddressSanitizer recommends.
target_compile_options(carena_overset PRIVATE $<$<CONFIG:Debug>:-O1>)
