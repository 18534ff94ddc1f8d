galata_add_test(NAME galata_cli_integration_tests LABEL integration
  SOURCES cli_test.cpp cli_failures_test.cpp determinism_tier2_test.cpp cli_test_support.cpp
  LIBS galata_cli)
target_compile_definitions(galata_cli_integration_tests PRIVATE
  GALATA_EXE="$<TARGET_FILE:galata>" GALATA_TRIM_EXE="$<TARGET_FILE:galata-trim>")
add_dependencies(galata_cli_integration_tests galata galata-trim)
galata_add_test(NAME galata_cli_unit_tests LABEL unit
  SOURCES capabilities_test.cpp
  LIBS galata_cli)
# The malformed-input corpus (tests/malformed/) through every command that reads a file.
galata_add_test(NAME galata_cli_corpus_tests LABEL integration
  SOURCES malformed_corpus_test.cpp
  LIBS galata::testing)
target_include_directories(galata_cli_corpus_tests PRIVATE ${PROJECT_SOURCE_DIR}/tests/malformed)
target_compile_definitions(galata_cli_corpus_tests PRIVATE
  GALATA_EXE="$<TARGET_FILE:galata>" GALATA_TRIM_EXE="$<TARGET_FILE:galata-trim>")
add_dependencies(galata_cli_corpus_tests galata galata-trim)
