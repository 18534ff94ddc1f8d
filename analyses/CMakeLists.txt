# galata::analyses: the pipeline layer between the solvers and their users. Linearisation,
# trim, loop building, mode labelling, the peak search (grid -> NLopt -> exact certificate)
# and the point pipeline (trim -> linearise -> modes -> loops).
galata_add_library(NAME galata_analyses EXPORT_NAME analyses HEADERS_BASE_DIR include
  SOURCES
  src/linearize.cpp
  src/aircraft_modes.cpp
  src/loops.cpp
  src/flight_condition.cpp
  src/trim.cpp
  src/peak_search.cpp
  src/multiloop_disk_margin.cpp
  src/sparse_systems.cpp
  src/sparse_cases.cpp
  PUBLIC galata::dispatch galata::robustness galata::sparse_lu
  PRIVATE galata::lapack Threads::Threads)

if(GALATA_BUILD_TESTS)
  add_subdirectory(tests)
endif()
add_subdirectory(reporting)
add_subdirectory(simulation)
add_subdirectory(study)
