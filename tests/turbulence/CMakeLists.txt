carena_add_gtest(test_turbulence LABELS unit SOURCES test_wall_distance.cpp test_sst.cpp
  PARTS core grid parallel io forces flow overset turbulence)
