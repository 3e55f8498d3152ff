carena_add_part(analysis
  grid_uncertainty.cpp imo_criteria.cpp maneuver_history.cpp maneuver_job.cpp maneuver_report.cpp
  maneuver_simulation.cpp metric_table.cpp sweep.cpp sweep_command.cpp turning_metrics.cpp
  zigzag_metrics.cpp)
target_link_libraries(carena_analysis PUBLIC carena_core carena_io carena_motion carena_control
  carena_sbs CLI11::CLI11 Threads::Threads)
