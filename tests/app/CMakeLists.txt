# The `carena` command line, run as a user would.
set(_cases ${CMAKE_CURRENT_SOURCE_DIR}/cases)

add_test(NAME cli.version COMMAND carena --version)
set_tests_properties(cli.version PROPERTIES LABELS unit PASS_REGULAR_EXPRESSION "^carena [0-9]+\\.[0-9]+\\.[0-9]+")

add_test(NAME cli.help_lists_commands COMMAND carena --help)
set_tests_properties(cli.help_lists_commands PROPERTIES LABELS unit
  PASS_REGULAR_EXPRESSION "run.*check|check.*run")

# Bad input: exit status 2 and a message naming file, line and key.
add_test(NAME cli.check_misspelled_key COMMAND carena check ${_cases}/misspelled_key.toml)
set_tests_properties(cli.check_misspelled_key PROPERTIES LABELS unit
  PASS_REGULAR_EXPRESSION "misspelled_key.toml:5: key 'case.descripton'.*did you mean 'description'")
add_test(NAME cli.check_misspelled_key_fails COMMAND carena check ${_cases}/misspelled_key.toml)
set_tests_properties(cli.check_misspelled_key_fails PROPERTIES LABELS unit WILL_FAIL TRUE)

add_test(NAME cli.check_bad_syntax COMMAND carena check ${_cases}/bad_syntax.toml)
set_tests_properties(cli.check_bad_syntax PROPERTIES LABELS unit
  PASS_REGULAR_EXPRESSION "bad_syntax.toml:3: TOML syntax error")

add_test(NAME cli.check_missing_file COMMAND carena check ${_cases}/no_such_case.toml)
set_tests_properties(cli.check_missing_file PROPERTIES LABELS unit
  PASS_REGULAR_EXPRESSION "no_such_case.toml: cannot open the case file")

add_test(NAME cli.unknown_job COMMAND carena check ${_cases}/unknown_job.toml)
set_tests_properties(cli.unknown_job PROPERTIES LABELS unit
  PASS_REGULAR_EXPRESSION "unknown_job.toml:3: key 'case.job': unknown job 'manouver'")

add_test(NAME cli.check_relaxation_without_conservative
  COMMAND carena check ${_cases}/relaxation_without_conservative.toml)
set_tests_properties(cli.check_relaxation_without_conservative PROPERTIES LABELS unit
  PASS_REGULAR_EXPRESSION
  "relaxation_without_conservative.toml:32: key 'flow.overset.fringe_relaxation'.*no effect without it")

add_test(NAME cli.check_correctors_with_conservative
  COMMAND carena check ${_cases}/correctors_with_conservative.toml)
set_tests_properties(cli.check_correctors_with_conservative PROPERTIES LABELS unit
  PASS_REGULAR_EXPRESSION
  "correctors_with_conservative.toml:10: key 'flow.pressure_correctors'.*conservative = true")

add_test(NAME docs.case_reference_is_current
  COMMAND ${CMAKE_COMMAND} -DCARENA=$<TARGET_FILE:carena>
    -DOUT=${CMAKE_CURRENT_BINARY_DIR}/case-reference.md
    -DREF=${PROJECT_SOURCE_DIR}/docs/case-reference.md -P ${CMAKE_CURRENT_SOURCE_DIR}/check_docs.cmake)
set_tests_properties(docs.case_reference_is_current PROPERTIES LABELS unit)

carena_add_gtest(test_io_plot LABELS unit PARTS core grid io SOURCES test_plot.cpp)
