galata_add_test(NAME galata_solvers_unit_tests LABEL unit
  SOURCES trim_solvers_test.cpp status_mapping_test.cpp riccati_ipopt_test.cpp
    dense_kkt_solver_test.cpp ipopt_adaptor_test.cpp nlopt_status_test.cpp local_maximize_test.cpp nlopt_solver_test.cpp
    ceres_generic_test.cpp embedding_ipopt_test.cpp thread_safety_test.cpp
  LIBS galata::dispatch galata::analyses galata::solver_newton galata::solver_ceres galata::solver_ipopt galata::solver_nlopt
       Ceres::ceres PkgConfig::IPOPT PkgConfig::LAPACKE NLopt::nlopt)
target_include_directories(galata_solvers_unit_tests PRIVATE ${PROJECT_SOURCE_DIR}/solvers)
