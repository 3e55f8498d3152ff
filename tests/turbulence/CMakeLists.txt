# The SST tests run the flow solver, so PETSc and OpenMPI keep their allocations to process exit
# as in tests/flow: leak detection is off for them in sanitizer builds (the other AddressSanitizer
# checks stay on).
set(_turbulence_env "")
if(CARENA_SANITIZE)
  set(_turbulence_env "ASAN_OPTIONS=detect_leaks=0")
endif()
# COST: its slowest test (SST around a moving overset grid) takes 4 s in a Release build and
# 110 s under the sanitizers, where it would otherwise start last and run alone.
carena_add_gtest(test_turbulence LABELS unit SOURCES test_wall_distance.cpp test_sst.cpp test_ddes.cpp
  PARTS core grid parallel io forces motion flow overset turbulence ENVIRONMENT ${_turbulence_env}
  COST 5)

# The NASA TMR flat plate end to end (cases/flatplate_sst.toml); the full form runs three grids
# (about 6 minutes on one core).
carena_add_gtest(test_flatplate LABELS validation SOURCES test_flatplate.cpp TIMEOUT 3600
  ENVIRONMENT ${_turbulence_env} COST 65)

# DDES switching on the Re 3900 cylinder (in-process, the fields inspected): about a minute in
# the short form, five in the full one.
carena_add_gtest(test_ddes_cylinder LABELS validation SOURCES test_ddes_cylinder.cpp TIMEOUT 3600
  PARTS core grid parallel io forces motion flow overset turbulence ENVIRONMENT ${_turbulence_env} COST 70)

# NACA 0012 at Re 6e6 against Ladson (1988): the short form runs 0 degrees to t = 6 (about two
# minutes on one core); the full form both angles (about 13 minutes).
carena_add_gtest(test_naca0012 LABELS validation SOURCES test_naca0012.cpp TIMEOUT 3600
  ENVIRONMENT ${_turbulence_env} COST 150)
