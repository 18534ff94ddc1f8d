# galata::reporting: the JSON, table and CSV writers of the result types, used by the CLI,
# validation, benchmarks and examples alike.
galata_add_library(NAME galata_reporting EXPORT_NAME reporting HEADERS_BASE_DIR include
  SOURCES src/json.cpp src/text.cpp
  PUBLIC galata::analyses galata::riccati nlohmann_json::nlohmann_json)

if(GALATA_BUILD_TESTS)
  galata_add_test(NAME galata_reporting_unit_tests LABEL unit
    SOURCES tests/json_test.cpp tests/text_test.cpp
    LIBS galata::reporting)
endif()
