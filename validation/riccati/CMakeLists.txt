# galata::riccati_collections: the CAREX and DAREX benchmark collections (generators written
# from SLICOT BB01AD/BB02AD, data files transcribed from SLICOT's), the benchmark report, and
# the validation suite that runs the Riccati solvers over every example.
set(GALATA_RICCATI_DATA_FILES
  carex_1_3.dat carex_1_4.dat carex_1_5.dat carex_1_6.dat carex_2_9_lqr.dat
  carex_2_9_kalman.dat carex_4_4.dat darex_1_5.dat darex_1_6.dat darex_1_7.dat darex_1_8.dat
  darex_1_10.dat darex_1_11.dat darex_1_13.dat)
list(TRANSFORM GALATA_RICCATI_DATA_FILES PREPEND "${CMAKE_CURRENT_SOURCE_DIR}/data/"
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

add_library(galata_riccati_collections
  src/example_support.cpp
  src/data_file.cpp
  src/carex.cpp
  src/carex_group4.cpp
  src/darex.cpp
  src/benchmark_report.cpp
  src/validation_plan.cpp
  src/weakly_controllable.cpp
  "${galata_riccati_embedded}"
)
add_library(galata::riccati_collections ALIAS galata_riccati_collections)
set_target_properties(galata_riccati_collections PROPERTIES
  EXPORT_NAME riccati_collections OUTPUT_NAME galata_riccati_collections)
target_include_directories(galata_riccati_collections PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(galata_riccati_collections
  PUBLIC galata::riccati galata::core
  PRIVATE $<BUILD_INTERFACE:galata::options>)
target_compile_features(galata_riccati_collections PUBLIC cxx_std_20)

if(GALATA_BUILD_TESTS)
  add_subdirectory(tests)
endif()
