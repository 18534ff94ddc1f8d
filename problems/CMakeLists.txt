# galata::problems: problems as values (trim), lowered to the solver-facing Program form, and
# the flight-dynamics functor used for linearisation. Knows no solver.
galata_add_library(NAME galata_problems EXPORT_NAME problems HEADERS_BASE_DIR include
  SOURCES
  src/program.cpp
  src/trim_problem.cpp
  src/flight_dynamics.cpp
  src/trim_catalogue.cpp
  src/riccati_program.cpp
  PUBLIC galata::models)

if(GALATA_BUILD_TESTS)
  add_subdirectory(tests)
endif()
