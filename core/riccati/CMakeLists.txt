# galata::riccati: CARE/DARE (ordered Schur / extended-pencil QZ + Newton refinement),
# Lyapunov/Stein solvers and LQR. LAPACK through galata::lapack.
galata_add_library(NAME galata_riccati EXPORT_NAME riccati HEADERS_BASE_DIR include
  SOURCES
  src/status.cpp
  src/input_checks.cpp
  src/quasi_triangular.cpp
  src/lyapunov.cpp
  src/residual.cpp
  src/scaling.cpp
  src/chord_factor.cpp
  src/subspace.cpp
  src/pencil_subspace.cpp
  src/spectral_split.cpp
  src/doubling.cpp
  src/closed_loop.cpp
  src/evidence.cpp
  src/diagnosis.cpp
  src/attempt.cpp
  src/riccati_engine.cpp
  src/care.cpp
  src/dare.cpp
  src/lqr.cpp
  PUBLIC galata::core
  PRIVATE galata::lapack)

if(GALATA_BUILD_TESTS)
  add_subdirectory(tests)
endif()
