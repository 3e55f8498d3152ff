add_executable(bench_mmg bench_mmg.cpp)
target_link_libraries(bench_mmg PRIVATE carena_core carena_grid carena_io carena_motion
  carena_control carena_sbs carena_analysis benchmark::benchmark Threads::Threads)
target_compile_definitions(bench_mmg PRIVATE CARENA_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
carena_set_warnings(bench_mmg)
carena_use_pch(bench_mmg)
