# galata::riccati: CARE/DARE (ordered Schur / extended-pencil QZ + Newton refinement),
# Lyapunov/Stein solvers and LQR. LAPACK (through LAPACKE) stays behind src/lapack.hpp.
add_library(galata_riccati
  src/status.cpp
  src/input_checks.cpp
  src/lapack.cpp
  src/quasi_triangular.cpp
  src/lyapunov.cpp
  src/residual.cpp
  src/scaling.cpp
  src/chord_factor.cpp
  src/subspace.cpp
  src/doubling.cpp
  src/closed_loop.cpp
  src/evidence.cpp
  src/diagnosis.cpp
  src/attempt.cpp
  src/riccati_engine.cpp
  src/care.cpp
  src/dare.cpp
  src/lqr.cpp
)
add_library(galata::riccati ALIAS galata_riccati)
set_target_properties(galata_riccati PROPERTIES EXPORT_NAME riccati OUTPUT_NAME galata_riccati)
target_include_directories(galata_riccati PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(galata_riccati
  PUBLIC galata::core
  PRIVATE PkgConfig::LAPACKE $<BUILD_INTERFACE:galata::options>)
target_compile_features(galata_riccati PUBLIC cxx_std_20)

if(GALATA_BUILD_TESTS)
  add_subdirectory(tests)
endif()
