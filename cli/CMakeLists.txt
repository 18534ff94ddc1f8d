# The command-line tools: `galata` (every capability as a subcommand) and `galata-trim`.
set(GALATA_VERSION_CPP "${CMAKE_CURRENT_BINARY_DIR}/version.cpp")
add_custom_target(galata_version_info
  COMMAND ${CMAKE_COMMAND} "-DSOURCE_DIR=${PROJECT_SOURCE_DIR}" "-DOUTPUT=${GALATA_VERSION_CPP}"
          -P "${CMAKE_CURRENT_SOURCE_DIR}/write_version.cmake"
  BYPRODUCTS "${GALATA_VERSION_CPP}"
  COMMENT "Recording the git revision")

# The commands, as a library the tools and the CLI's tests link (not installed).
galata_add_library(NAME galata_cli EXPORT_NAME cli HEADERS_BASE_DIR src INTERNAL
  SOURCES
  src/cli_common.cpp
  src/commands_core.cpp
  src/commands_flight.cpp
  src/commands_robustness.cpp
  src/commands_riccati.cpp
  src/commands_simulation.cpp
  src/commands_study.cpp
  src/sparse_route.cpp
  "${GALATA_VERSION_CPP}"
  PUBLIC galata::validation galata::analyses galata::simulation galata::study galata::reporting galata::robustness galata::riccati galata::riccati_collections
         CLI11::CLI11 nlohmann_json::nlohmann_json)
add_dependencies(galata_cli galata_version_info)

add_executable(galata src/galata_main.cpp)
target_link_libraries(galata PRIVATE galata::cli galata::options)
add_executable(galata-trim src/galata_trim_main.cpp)
target_link_libraries(galata-trim PRIVATE galata::cli galata::options)

if(GALATA_BUILD_TESTS)
  add_subdirectory(tests)
endif()
