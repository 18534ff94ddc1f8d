# Running the tools from the tests (cli_test_support), compiled once for the executables below.
galata_add_library(NAME galata_cli_test_support EXPORT_NAME cli_test_support INTERNAL
  SOURCES cli_test_support.cpp
  PUBLIC galata::testing nlohmann_json::nlohmann_json)
target_compile_definitions(galata_cli_test_support PRIVATE
  GALATA_EXE="$<TARGET_FILE:galata>" GALATA_TRIM_EXE="$<TARGET_FILE:galata-trim>")
add_dependencies(galata_cli_test_support galata galata-trim)

galata_add_test(NAME galata_cli_integration_tests LABEL integration
  SOURCES cli_test.cpp cli_failures_test.cpp determinism_tier2_test.cpp analyse_test.cpp simulate_test.cpp plot_test.cpp
          sparse_test.cpp diskmargin_at_test.cpp study_cli_test.cpp
  LIBS galata::cli galata::cli_test_support)
# The tier-2 determinism test runs this build's example programs beside another build's.
target_compile_definitions(galata_cli_integration_tests PRIVATE
  GALATA_EXAMPLES_DIR="$<TARGET_FILE_DIR:nt33a_lateral_mimo>")
add_dependencies(galata_cli_integration_tests nt33a_trim_and_linearise nt33a_bank_loop_margins
                 nt33a_lateral_mimo)
# galata study report in headless Chromium; the screenshot is decoded with zlib (zlib1g-dev).
find_package(ZLIB REQUIRED)
galata_add_test(NAME galata_cli_report_tests LABEL integration
  SOURCES study_report_test.cpp
  LIBS galata::cli_test_support ZLIB::ZLIB)
galata_add_test(NAME galata_cli_unit_tests LABEL unit
  SOURCES capabilities_test.cpp
  LIBS galata::cli)
# The malformed-input corpus (tests/malformed/) through every command that reads a file.
galata_add_test(NAME galata_cli_corpus_tests LABEL integration
  SOURCES malformed_corpus_test.cpp
  LIBS galata::cli_test_support)
target_include_directories(galata_cli_corpus_tests PRIVATE ${PROJECT_SOURCE_DIR}/tests/malformed)
target_compile_definitions(galata_cli_corpus_tests PRIVATE
  GALATA_EXE="$<TARGET_FILE:galata>" GALATA_TRIM_EXE="$<TARGET_FILE:galata-trim>")

# galata-study-mpi under mpirun -n 2 (as root OpenMPI needs the two ALLOW_RUN_AS_ROOT variables,
# and --oversubscribe on 2 cores): its merged records against the threaded run's.
if(TARGET galata-study-mpi)
  find_program(GALATA_MPIRUN NAMES mpirun REQUIRED)
  add_test(NAME StudyMpi.TwoRanksGiveTheThreadedRunsRecords
    COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/study_mpi_test.sh ${GALATA_MPIRUN} $<TARGET_FILE:galata-study-mpi>
            $<TARGET_FILE:galata> ${PROJECT_SOURCE_DIR})
  set_tests_properties(StudyMpi.TwoRanksGiveTheThreadedRunsRecords PROPERTIES LABELS integration TIMEOUT 300)
endif()
