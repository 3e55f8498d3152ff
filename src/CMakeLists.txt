# One folder per part; each folder's CMakeLists.txt calls carena_add_part(). The order is the
# order of dependence; a part may link only parts listed before it.
set(CARENA_PART_FOLDERS core grid io parallel motion control sbs analysis propulsion forces overset
  flow turbulence freesurface app)
foreach(part ${CARENA_PART_FOLDERS})
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${part}/CMakeLists.txt)
    add_subdirectory(${part})
  endif()
endforeach()
