# Examples, each run end to end by the tests (label integration).
add_executable(nt33a_trim_and_linearise nt33a-trim-and-linearise/main.cpp)
target_link_libraries(nt33a_trim_and_linearise PRIVATE galata::analyses galata::options)

add_executable(nt33a_bank_loop_margins nt33a-bank-loop-margins/main.cpp)
target_link_libraries(nt33a_bank_loop_margins PRIVATE galata::analyses galata::reporting galata::options)
add_executable(nt33a_lateral_mimo nt33a-lateral-mimo/main.cpp)
target_link_libraries(nt33a_lateral_mimo PRIVATE galata::analyses galata::options)

if(GALATA_BUILD_TESTS)
  foreach(example nt33a_bank_loop_margins nt33a_lateral_mimo)
    add_test(NAME Examples.${example} COMMAND ${example} "${PROJECT_SOURCE_DIR}/models/nt33a/nt33a-fc1.yaml")
    set_tests_properties(Examples.${example} PROPERTIES LABELS integration)
  endforeach()
  add_test(NAME Examples.Nt33aTrimAndLinearise
           COMMAND nt33a_trim_and_linearise "${PROJECT_SOURCE_DIR}/models/nt33a/nt33a-fc1.yaml")
  # The program exits non-zero unless every solver trims and the two linearisations agree.
  set_tests_properties(Examples.Nt33aTrimAndLinearise PROPERTIES LABELS integration)
  add_test(NAME Install.EmbeddingExampleBuildsAgainstTheInstalledPackage
           COMMAND ${CMAKE_COMMAND} "-DBUILD_DIR=${PROJECT_BINARY_DIR}" "-DSOURCE_DIR=${PROJECT_SOURCE_DIR}"
                   "-DWORK_DIR=${PROJECT_BINARY_DIR}/install-test" -P "${CMAKE_CURRENT_SOURCE_DIR}/embedding/check_install.cmake")
  set_tests_properties(Install.EmbeddingExampleBuildsAgainstTheInstalledPackage PROPERTIES LABELS integration TIMEOUT 600)
endif()
