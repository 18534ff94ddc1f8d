# galata::solver_nlopt: bounded local maximisation with NLopt, and the design-route peak search
# (grid -> NLopt local search -> exact level-set check). The only place <nlopt.hpp> is
# included; no NLopt type appears in its public headers.
add_library(galata_solver_nlopt
  src/nlopt_status.cpp
  src/local_maximize.cpp
  src/peak_search.cpp
)
add_library(galata::solver_nlopt ALIAS galata_solver_nlopt)
set_target_properties(galata_solver_nlopt PROPERTIES EXPORT_NAME solver_nlopt)
target_include_directories(galata_solver_nlopt PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
# NLopt 2.7 ships the C++ wrapper as a header over the C library: link whichever target the
# installed package exports.
if(TARGET NLopt::nlopt_cxx)
  set(_galata_nlopt_target NLopt::nlopt_cxx)
else()
  set(_galata_nlopt_target NLopt::nlopt)
endif()
target_link_libraries(galata_solver_nlopt
  PUBLIC galata::solvers galata::robustness
  PRIVATE ${_galata_nlopt_target} $<BUILD_INTERFACE:galata::options>)

if(GALATA_BUILD_TESTS)
  galata_add_test(NAME galata_solver_nlopt_unit_tests LABEL unit
    SOURCES tests/nlopt_status_test.cpp tests/local_maximize_test.cpp tests/peak_search_test.cpp
            tests/thread_safety_test.cpp
    LIBS galata::solver_nlopt ${_galata_nlopt_target})
endif()
