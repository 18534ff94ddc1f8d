# galata_add_test(NAME <target> LABEL <label> SOURCES ... LIBS ...)
# One test executable per (module, label); every test in it carries the ctest label, so
# `ctest -L validation` runs exactly the validation suite.
function(galata_add_test)
  cmake_parse_arguments(ARG "" "NAME;LABEL;TIMEOUT" "SOURCES;LIBS" ${ARGN})
  if(NOT ARG_TIMEOUT)
    set(ARG_TIMEOUT 600)
  endif()
  add_executable(${ARG_NAME} ${ARG_SOURCES})
  target_link_libraries(${ARG_NAME} PRIVATE ${ARG_LIBS} galata::testing GTest::gtest GTest::gmock
    galata::floating_point)
  gtest_discover_tests(${ARG_NAME}
    PROPERTIES LABELS "${ARG_LABEL}" TIMEOUT ${ARG_TIMEOUT}
    WORKING_DIRECTORY "${PROJECT_SOURCE_DIR}"
    DISCOVERY_TIMEOUT 60)
  set_property(GLOBAL APPEND PROPERTY GALATA_TEST_EXECUTABLES ${ARG_NAME})
endfunction()
