# galata::riccati_collections: the CAREX and DAREX benchmark collections (generators written
# from SLICOT BB01AD/BB02AD, data files transcribed from SLICOT's by tools/), the benchmark
# report and the validation plan: a library of benchmark problems beside galata::riccati,
# beneath both the benchmarks and the validation suite (validation/riccati/tests/).
set(galata_riccati_data_files
  carex_1_3.dat carex_1_4.dat carex_1_5.dat carex_1_6.dat carex_2_9_lqr.dat
  carex_2_9_kalman.dat carex_4_4.dat darex_1_5.dat darex_1_6.dat darex_1_7.dat darex_1_8.dat
  darex_1_10.dat darex_1_11.dat darex_1_13.dat)
list(TRANSFORM galata_riccati_data_files PREPEND "${CMAKE_CURRENT_SOURCE_DIR}/data/"
     OUTPUT_VARIABLE galata_riccati_data_paths)
set(galata_riccati_embedded "${CMAKE_CURRENT_BINARY_DIR}/embedded_riccati_data.cpp")
add_custom_command(
  OUTPUT "${galata_riccati_embedded}"
  COMMAND ${CMAKE_COMMAND} "-DOUTPUT=${galata_riccati_embedded}"
          "-DINPUTS=${galata_riccati_data_paths}"
          -P "${CMAKE_CURRENT_SOURCE_DIR}/cmake/embed_data.cmake"
  DEPENDS ${galata_riccati_data_paths} "${CMAKE_CURRENT_SOURCE_DIR}/cmake/embed_data.cmake"
  COMMENT "Embedding the CAREX/DAREX data files"
  VERBATIM)

galata_add_library(NAME galata_riccati_collections EXPORT_NAME riccati_collections HEADERS_BASE_DIR include
  SOURCES
  src/example_support.cpp
  src/data_file.cpp
  src/carex.cpp
  src/carex_group4.cpp
  src/darex.cpp
  src/benchmark_report.cpp
  src/validation_plan.cpp
  src/weakly_controllable.cpp
  "${galata_riccati_embedded}"
  PUBLIC galata::riccati galata::core)

if(GALATA_BUILD_TESTS)
  # The generators and data files themselves; the solvers are validated against them in
  # validation/riccati/tests/.
  galata_add_test(NAME galata_riccati_collections_unit_tests LABEL unit
    SOURCES tests/data_file_test.cpp tests/definitions_test.cpp tests/weakly_controllable_test.cpp
    LIBS galata::riccati_collections)
endif()
