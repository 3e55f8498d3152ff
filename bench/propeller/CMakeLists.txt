add_executable(bench_propeller bench_propeller.cpp)
target_link_libraries(bench_propeller PRIVATE carena_core carena_grid carena_io carena_propulsion
  benchmark::benchmark Threads::Threads)
target_compile_definitions(bench_propeller PRIVATE CARENA_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
carena_set_warnings(bench_propeller)
carena_use_pch(bench_propeller)
