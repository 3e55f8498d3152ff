carena_add_gtest(test_grid LABELS unit
  SOURCES test_metrics.cpp test_quality.cpp test_generators.cpp test_grid_case.cpp
  PARTS core grid)
# The grid job and `carena grid` end to end (Plot3D and VTK through src/io).
carena_add_gtest(test_grid_job LABELS unit SOURCES test_grid_job.cpp
  PARTS core grid parallel io forces overset motion flow app)
