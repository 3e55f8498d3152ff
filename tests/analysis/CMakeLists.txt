carena_add_gtest(test_analysis LABELS unit SOURCES test_metrics.cpp test_grid_uncertainty.cpp
  PARTS core grid io motion control sbs analysis)
carena_add_gtest(test_maneuver_cases LABELS regression SOURCES test_maneuver_cases.cpp
  PARTS core grid io motion control sbs analysis)

# Every shipped MMG case validates (`carena check`), and one runs end to end from the command line.
file(GLOB _mmg_cases ${PROJECT_SOURCE_DIR}/cases/kcs_mmg_*.toml ${PROJECT_SOURCE_DIR}/cases/kvlcc2_mmg_*.toml)
foreach(_case ${_mmg_cases})
  get_filename_component(_name ${_case} NAME_WE)
  add_test(NAME maneuver.check_${_name} COMMAND carena check ${_case})
  set_tests_properties(maneuver.check_${_name} PROPERTIES LABELS unit
    PASS_REGULAR_EXPRESSION "is valid")
endforeach()
add_test(NAME maneuver.run_kcs_zigzag_10_10
  COMMAND carena run ${PROJECT_SOURCE_DIR}/cases/kcs_mmg_zigzag_10_10.toml
    --output ${PROJECT_BINARY_DIR}/test-output/kcs_mmg_zigzag_10_10 --overwrite)
set_tests_properties(maneuver.run_kcs_zigzag_10_10 PROPERTIES LABELS regression
  PASS_REGULAR_EXPRESSION "imo_first_overshoot_pass +PASS")
add_test(NAME maneuver.sweep_kcs
  COMMAND carena sweep ${PROJECT_SOURCE_DIR}/cases/kcs_mmg_zigzag_10_10.toml --rudder 10,20
    --speed "20 kn,24 kn" --output ${PROJECT_BINARY_DIR}/test-output/kcs_sweep)
set_tests_properties(maneuver.sweep_kcs PROPERTIES LABELS regression
  PASS_REGULAR_EXPRESSION "rudder +20 +speed +24 kn +overshoot_1 13.86")
add_test(NAME maneuver.unknown_force_model
  COMMAND carena check ${PROJECT_SOURCE_DIR}/cases/kcs_mmg_zigzag_10_10.toml --set maneuver.model=mgg)
set_tests_properties(maneuver.unknown_force_model PROPERTIES LABELS unit
  PASS_REGULAR_EXPRESSION "--set: key 'maneuver.model': unknown force model 'mgg'; did you mean 'mmg'")
