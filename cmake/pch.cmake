# Precompiled headers. The standard and third-party headers that most sources include are parsed
# once per build instead of once per source: every part and the executables reuse the header of
# carena_pch, every test executable that of carena_test_pch (the same headers and GoogleTest).
# A clean build (CI makes two) takes about a quarter less processor time. Only headers that never
# change with the project go in.
#
# GCC takes a precompiled header only where the macros it depends on are defined alike, and CMake
# adds -Winvalid-pch, so a mismatch stops the build (-Werror) instead of passing unnoticed.
# That is why _FORTIFY_SOURCE, which PETSc's pkg-config file gives to the parts that use it, is
# given to every target (cmake/dependencies.cmake).
#
# Turn it off (-DCARENA_PRECOMPILED_HEADERS=OFF) to check that every source includes what it uses:
# the forced include hides a missing one.
option(CARENA_PRECOMPILED_HEADERS "Precompile the common standard and third-party headers" ON)
set(CARENA_PCH_HEADERS
  <algorithm> <array> <cmath> <cstddef> <cstdint> <filesystem> <fstream> <functional> <limits>
  <map> <memory> <numbers> <optional> <sstream> <string> <utility> <vector>
  <fmt/format.h> <spdlog/spdlog.h> <Eigen/Core> <Eigen/Geometry>)

if(CARENA_PRECOMPILED_HEADERS)
  add_library(carena_pch OBJECT ${PROJECT_SOURCE_DIR}/cmake/pch.cpp)
  target_link_libraries(carena_pch PRIVATE fmt::fmt spdlog::spdlog Eigen3::Eigen)
  target_precompile_headers(carena_pch PRIVATE ${CARENA_PCH_HEADERS})
  carena_set_warnings(carena_pch)
  if(CARENA_BUILD_TESTS)
    add_library(carena_test_pch OBJECT ${PROJECT_SOURCE_DIR}/cmake/pch.cpp)
    target_link_libraries(carena_test_pch PRIVATE fmt::fmt spdlog::spdlog Eigen3::Eigen
      GTest::gtest)
    target_precompile_headers(carena_test_pch PRIVATE ${CARENA_PCH_HEADERS} <gtest/gtest.h>)
    carena_set_warnings(carena_test_pch)
  endif()
endif()

# carena_use_pch(<target> [TEST]): the target reuses carena_pch's header (TEST: carena_test_pch's).
# A folder whose targets take another optimisation level in Debug (GCC then refuses a header
# built at -O0) sets CARENA_OWN_PCH before adding them: in Debug each builds its own header.
# (Single-configuration generators only, as the Makefile uses: CMAKE_BUILD_TYPE decides.)
function(carena_use_pch target)
  if(NOT CARENA_PRECOMPILED_HEADERS)
    return()
  endif()
  set(_headers ${CARENA_PCH_HEADERS})
  set(_from carena_pch)
  if(ARGV1 STREQUAL "TEST")
    list(APPEND _headers <gtest/gtest.h>)
    set(_from carena_test_pch)
  endif()
  string(TOLOWER "${CMAKE_BUILD_TYPE}" _type)
  if(CARENA_OWN_PCH AND _type STREQUAL "debug")
    target_precompile_headers(${target} PRIVATE ${_headers})
  else()
    target_precompile_headers(${target} REUSE_FROM ${_from})
  endif()
endfunction()
