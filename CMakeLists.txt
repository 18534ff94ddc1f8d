cmake_minimum_required(VERSION 3.25)

file(STRINGS "${CMAKE_CURRENT_SOURCE_DIR}/VERSION" GALATA_VERSION LIMIT_COUNT 1)
project(galata VERSION ${GALATA_VERSION} LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)

option(GALATA_WERROR "Treat compiler warnings as errors" ON)
option(GALATA_BUILD_TESTS "Build the test suite" ON)
option(GALATA_BUILD_BENCHMARKS "Build the benchmarks" ON)
# The loaders' libFuzzer targets (fuzz/); needs clang: use the `fuzz` preset, whose build preset
# builds only those targets and what they link (core and models).
option(GALATA_BUILD_FUZZERS "Build the libFuzzer targets" OFF)

include(GNUInstallDirs)
include(cmake/GalataOptions.cmake)
include(cmake/GalataLibrary.cmake)
include(cmake/GalataDependencies.cmake)

if(GALATA_BUILD_TESTS)
  enable_testing()
  include(GoogleTest)
  include(cmake/GalataTesting.cmake)
endif()

# Dependencies point one way: core <- models <- problems <- solvers <- analyses <- {cli,
# validation, benchmarks, examples}. See DEVELOPERS.md. Every library is declared through
# galata_add_library (cmake/GalataLibrary.cmake).
add_subdirectory(core)
add_subdirectory(models)
add_subdirectory(problems)
add_subdirectory(solvers)
add_subdirectory(analyses)
add_subdirectory(validation)
add_subdirectory(cli)
if(GALATA_BUILD_BENCHMARKS)
  add_subdirectory(benchmarks)
endif()
add_subdirectory(examples)
if(GALATA_BUILD_FUZZERS)
  add_subdirectory(fuzz)
endif()

if(GALATA_BUILD_TESTS)
  # Every test name the validation registry cites must exist in some test executable.
  get_property(galata_test_executables GLOBAL PROPERTY GALATA_TEST_EXECUTABLES)
  set(galata_test_paths "")
  foreach(exe IN LISTS galata_test_executables)
    list(APPEND galata_test_paths "$<TARGET_FILE:${exe}>")
  endforeach()
  add_test(NAME Registry.EveryCitedTestIsRegistered COMMAND galata_check_cited_tests ${galata_test_paths})
  set_tests_properties(Registry.EveryCitedTestIsRegistered PROPERTIES LABELS validation)
  # Every library target links alone (with what it declares), built with the rest.
  add_subdirectory(tests/link_alone)
endif()

include(cmake/GalataInstall.cmake)
