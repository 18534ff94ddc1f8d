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

# The design-study runner on MPI ranks (ADR 0015), when MPI is found.
if(MPI_CXX_FOUND)
  add_executable(galata-study-mpi src/galata_study_mpi_main.cpp)
  # MPI first: Ipopt's MUMPS brings its sequential stand-in (/usr/include/mumps_seq/mpi.h,
  # libmpiseq), whose header must not shadow OpenMPI's nor its symbols bind before OpenMPI's.
  target_include_directories(galata-study-mpi BEFORE PRIVATE $<TARGET_PROPERTY:MPI::MPI_CXX,INTERFACE_INCLUDE_DIRECTORIES>)
  target_link_libraries(galata-study-mpi PRIVATE MPI::MPI_CXX galata::study CLI11::CLI11 galata::options)
  install(TARGETS galata-study-mpi RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
endif()

if(GALATA_BUILD_TESTS)
  add_subdirectory(tests)
endif()
