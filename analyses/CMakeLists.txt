# galata::analyses: the pipeline layer between the solvers and their users. Linearisation,
# trim, loop building, mode labelling, the peak search (grid -> NLopt -> exact certificate)
# and the point pipeline (trim -> linearise -> modes -> loops).
add_library(galata_analyses
  src/linearize.cpp
  src/aircraft_modes.cpp
  src/loops.cpp
  src/flight_condition.cpp
  src/trim.cpp
  src/peak_search.cpp
)
add_library(galata::analyses ALIAS galata_analyses)
set_target_properties(galata_analyses PROPERTIES EXPORT_NAME analyses)
target_include_directories(galata_analyses PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(galata_analyses PUBLIC galata::dispatch galata::robustness PRIVATE $<BUILD_INTERFACE:galata::options>)

if(GALATA_BUILD_TESTS)
  add_subdirectory(tests)
endif()
add_subdirectory(reporting)
