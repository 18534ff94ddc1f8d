# galata::solvers   the interface, the shared status and result, and the verification every
#                   result passes through (Solve()).
# galata::solver_*  one adaptor per solver library; only solvers/<name>/ includes its headers.
# galata::dispatch  the one place a solver is chosen (MakeSolver, by SolverId); the pipeline
#                   layer (analyses/) links this.
add_library(galata_solvers src/solve_status.cpp src/solver.cpp)
add_library(galata::solvers ALIAS galata_solvers)
set_target_properties(galata_solvers PROPERTIES EXPORT_NAME solvers)
target_include_directories(galata_solvers PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(galata_solvers PUBLIC galata::problems PRIVATE $<BUILD_INTERFACE:galata::options>)

add_library(galata_solver_newton newton/newton_solver.cpp)
set_target_properties(galata_solver_newton PROPERTIES EXPORT_NAME solver_newton)
target_link_libraries(galata_solver_newton PUBLIC galata::solvers PRIVATE $<BUILD_INTERFACE:galata::options>)

add_library(galata_solver_ceres ceres/ceres_solver.cpp)
set_target_properties(galata_solver_ceres PROPERTIES EXPORT_NAME solver_ceres)
target_link_libraries(galata_solver_ceres PUBLIC galata::solvers PRIVATE Ceres::ceres $<BUILD_INTERFACE:galata::options>)

add_library(galata_solver_ipopt ipopt/ipopt_solver.cpp ipopt/dense_kkt_solver.cpp
  ipopt/lagrangian_hessian.cpp)
set_target_properties(galata_solver_ipopt PROPERTIES EXPORT_NAME solver_ipopt)
target_link_libraries(galata_solver_ipopt PUBLIC galata::solvers PRIVATE PkgConfig::IPOPT PkgConfig::LAPACKE $<BUILD_INTERFACE:galata::options>)

add_library(galata_solver_nlopt nlopt/nlopt_solver.cpp nlopt/local_maximize.cpp nlopt/nlopt_status.cpp)
set_target_properties(galata_solver_nlopt PROPERTIES EXPORT_NAME solver_nlopt)
target_link_libraries(galata_solver_nlopt PUBLIC galata::solvers PRIVATE NLopt::nlopt $<BUILD_INTERFACE:galata::options>)

add_library(galata_dispatch dispatch/dispatch.cpp)
add_library(galata::dispatch ALIAS galata_dispatch)
set_target_properties(galata_dispatch PROPERTIES EXPORT_NAME dispatch)
target_include_directories(galata_dispatch PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/dispatch/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(galata_dispatch
  PUBLIC galata::solvers
  PRIVATE galata_solver_newton galata_solver_ceres galata_solver_ipopt galata_solver_nlopt $<BUILD_INTERFACE:galata::options>)

if(GALATA_BUILD_TESTS)
  add_subdirectory(tests)
endif()
