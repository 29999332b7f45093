# Integration tests: run the executables on the examples and on generated bad inputs
# (tests/cases/*.py). Every case writes under build/test-out/<case>/; the last test validates every
# manifest written there against schemas/.

set(SPECQUAD_TEST_OUT ${CMAKE_BINARY_DIR}/test-out)
set(case_env
  "SPECQUAD_SOURCE_DIR=${CMAKE_SOURCE_DIR}"
  "SPECQUAD_BIN=${CMAKE_BINARY_DIR}/bin"
  "SPECQUAD_TEST_OUT=${SPECQUAD_TEST_OUT}")

# specquad_case(<file> <case>): one ctest per case function in tests/cases/<file>.py.
function(specquad_case file case)
  add_test(NAME "integration: ${file}.${case}"
    COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/cases/run.py ${file} ${case}
    WORKING_DIRECTORY ${CMAKE_SOURCE_DIR})
  set_tests_properties("integration: ${file}.${case}" PROPERTIES
    ENVIRONMENT "${case_env}" TIMEOUT 600 FIXTURES_REQUIRED test_out)
  set_property(GLOBAL APPEND PROPERTY specquad_cases "integration: ${file}.${case}")
endfunction()

# A fresh output tree for every ctest run, so the validator sees only this run's manifests.
add_test(NAME "integration: fresh test-out directory"
  COMMAND ${CMAKE_COMMAND} -E rm -rf ${SPECQUAD_TEST_OUT})
set_tests_properties("integration: fresh test-out directory" PROPERTIES FIXTURES_SETUP test_out)

# Discover cases: every function named case_* in tests/cases/<file>.py.
file(GLOB case_files CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/cases/test_*.py)
foreach(path ${case_files})
  get_filename_component(file ${path} NAME_WE)
  file(STRINGS ${path} defs REGEX "^def case_[a-z0-9_]+\\(")
  foreach(def ${defs})
    string(REGEX REPLACE "^def case_([a-z0-9_]+)\\(.*" "\\1" case ${def})
    specquad_case(${file} ${case})
  endforeach()
endforeach()

add_test(NAME "integration: every manifest validates against its schema"
  COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/validate_manifests.py
          ${CMAKE_SOURCE_DIR}/schemas ${SPECQUAD_TEST_OUT})
# Runs after every case (DEPENDS orders without skipping when a case failed).
get_property(all_cases GLOBAL PROPERTY specquad_cases)
set_tests_properties("integration: every manifest validates against its schema" PROPERTIES
  DEPENDS "${all_cases}")
