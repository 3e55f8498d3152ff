add_executable(bench_flow bench_flow.cpp)
target_link_libraries(bench_flow PRIVATE carena_core carena_grid carena_parallel carena_io carena_forces carena_overset
  carena_motion carena_flow benchmark::benchmark Threads::Threads)
carena_set_warnings(bench_flow)
carena_use_pch(bench_flow)
