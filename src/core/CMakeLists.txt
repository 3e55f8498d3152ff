carena_add_part(core
  case.cpp command.cpp error.cpp log.cpp process.cpp progress.cpp runner.cpp schema.cpp stages.cpp
  strings.cpp summary.cpp timers.cpp units.cpp)
target_link_libraries(carena_core PUBLIC fmt::fmt spdlog::spdlog Eigen3::Eigen
  PRIVATE PkgConfig::TOMLPP)
