add_executable(bench_overset bench_assembly.cpp)
target_link_libraries(bench_overset PRIVATE carena_core carena_grid carena_io carena_overset
  benchmark::benchmark Threads::Threads)
target_include_directories(bench_overset PRIVATE ${PROJECT_SOURCE_DIR}/tests)
carena_set_warnings(bench_overset)
carena_use_pch(bench_overset)
