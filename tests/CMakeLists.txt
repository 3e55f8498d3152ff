# carena_add_gtest(<name> LABELS <label...> SOURCES <file...> [PARTS <part...>]): one GoogleTest
# executable, each TEST registered with CTest under the given labels (unit, regression,
# validation). ENVIRONMENT sets variables for every test. PARTS (e.g. core grid) links only those
# parts' objects, so one part's tests build while another part is being worked on; without PARTS
# the whole library is linked. COST (about the seconds of the slowest test in the short form)
# lets `ctest -j` start the long tests first on a fresh build, which has no timings of its own
# yet; without it they start last, by test number, and the last runs alone.
include(GoogleTest)
# unit-tests builds what the unit-labelled tests run, and no more: `make asan` builds only it.
add_custom_target(unit-tests)
add_dependencies(unit-tests carena)
function(carena_add_gtest name)
  cmake_parse_arguments(T "" "TIMEOUT;COST" "LABELS;SOURCES;PARTS;ENVIRONMENT" ${ARGN})
  add_executable(${name} ${T_SOURCES})
  if(T_PARTS)
    list(TRANSFORM T_PARTS PREPEND carena_)
    target_link_libraries(${name} PRIVATE ${T_PARTS})
  else()
    target_link_libraries(${name} PRIVATE carena::all)
  endif()
  target_link_libraries(${name} PRIVATE GTest::gtest GTest::gtest_main Threads::Threads)
  target_include_directories(${name} PRIVATE ${PROJECT_SOURCE_DIR}/tests)
  target_compile_definitions(${name} PRIVATE CARENA_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
    CARENA_BINARY_DIR="${PROJECT_BINARY_DIR}")
  carena_set_warnings(${name})
  carena_use_pch(${name} TEST)
  if(NOT T_TIMEOUT)
    set(T_TIMEOUT 300)
  endif()
  # An empty value would swallow the next property's name, so optional ones go in only when set.
  set(_properties LABELS "${T_LABELS}" TIMEOUT ${T_TIMEOUT})
  if(T_COST)
    list(APPEND _properties COST ${T_COST})
  endif()
  if(T_ENVIRONMENT)
    list(APPEND _properties ENVIRONMENT "${T_ENVIRONMENT}")
  endif()
  if("unit" IN_LIST T_LABELS)
    add_dependencies(unit-tests ${name})
  endif()
  gtest_discover_tests(${name} PROPERTIES ${_properties} DISCOVERY_TIMEOUT 60)
endfunction()

file(GLOB _test_dirs LIST_DIRECTORIES true CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*)
foreach(_d ${_test_dirs})
  if(IS_DIRECTORY ${_d} AND EXISTS ${_d}/CMakeLists.txt)
    add_subdirectory(${_d})
  endif()
endforeach()
