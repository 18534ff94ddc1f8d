# galata::reporting: the JSON writers of every result type, one per type, used by the CLI,
# validation, benchmarks and examples alike.
add_library(galata_reporting src/json.cpp)
add_library(galata::reporting ALIAS galata_reporting)
set_target_properties(galata_reporting PROPERTIES EXPORT_NAME reporting)
target_include_directories(galata_reporting PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(galata_reporting
  PUBLIC galata::analyses galata::riccati nlohmann_json::nlohmann_json
  PRIVATE $<BUILD_INTERFACE:galata::options>)

if(GALATA_BUILD_TESTS)
  galata_add_test(NAME galata_reporting_unit_tests LABEL unit
    SOURCES tests/json_test.cpp
    LIBS galata::reporting)
endif()
