cmake_minimum_required(VERSION 3.25)
project(carena VERSION 0.1.0 LANGUAGES CXX C)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(CARENA_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(CARENA_BUILD_TESTS "Build the test suite" ON)
option(CARENA_BUILD_BENCH "Build the benchmarks" OFF)

include(cmake/warnings.cmake)
include(cmake/dependencies.cmake)
include(cmake/pch.cmake)

# One OBJECT library per part of src/. Object files are linked whole, so self-registering
# models are never dropped by the linker. carena_lib gathers every part into one archive.
set_property(GLOBAL PROPERTY CARENA_PARTS "")
function(carena_add_part name)
  add_library(carena_${name} OBJECT ${ARGN})
  target_include_directories(carena_${name} PUBLIC ${PROJECT_SOURCE_DIR}/src)
  carena_set_warnings(carena_${name})
  carena_use_pch(carena_${name})
  set_property(GLOBAL APPEND PROPERTY CARENA_PARTS carena_${name})
endfunction()

add_subdirectory(src)

# carena_lib holds the objects of every part; carena::all links it with --whole-archive so
# static registrations survive.
get_property(_parts GLOBAL PROPERTY CARENA_PARTS)
add_library(carena_lib STATIC)
target_link_libraries(carena_lib PUBLIC ${_parts})
add_library(carena_all INTERFACE)
target_link_libraries(carena_all INTERFACE "$<LINK_LIBRARY:WHOLE_ARCHIVE,carena_lib>")
add_library(carena::all ALIAS carena_all)

add_executable(carena src/app/main.cpp)
target_link_libraries(carena PRIVATE carena::all)
carena_set_warnings(carena)
carena_use_pch(carena)

if(CARENA_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(CARENA_BUILD_BENCH)
  add_subdirectory(bench)
endif()
