set(CARENA_OWN_PCH ON)  # -O1 in Debug (below), as src/overset
carena_add_gtest(test_overset LABELS unit PARTS core grid io overset
  SOURCES test_trilinear.cpp test_search.cpp test_holes.cpp test_assembly.cpp test_lagged.cpp
  test_surface_weights.cpp)
# As for the part itself: Eigen unoptimised is too slow for the sanitizer run.
target_compile_options(test_overset PRIVATE $<$<CONFIG:Debug>:-O1>)
