galata_add_test(NAME galata_solvers_unit_tests LABEL unit
  SOURCES trim_solvers_test.cpp status_mapping_test.cpp linearize_test.cpp riccati_ipopt_test.cpp
    dense_kkt_solver_test.cpp ipopt_adaptor_test.cpp thread_safety_test.cpp
  LIBS galata::dispatch galata_solver_newton galata_solver_ceres galata_solver_ipopt Ceres::ceres PkgConfig::IPOPT PkgConfig::LAPACKE)
target_include_directories(galata_solvers_unit_tests PRIVATE ${PROJECT_SOURCE_DIR}/solvers)
galata_add_test(NAME galata_solvers_determinism_tests LABEL determinism
  SOURCES determinism_test.cpp
  LIBS galata::dispatch)
