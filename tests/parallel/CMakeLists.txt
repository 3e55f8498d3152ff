carena_add_gtest(test_parallel LABELS unit SOURCES test_halo.cpp PARTS core grid parallel)
