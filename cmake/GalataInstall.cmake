# `cmake --install` puts the libraries, headers, the tools and a galataConfig.cmake in place,
# so that design studies can `find_package(galata)`.
include(CMakePackageConfigHelpers)

install(TARGETS galata_core galata_robustness galata_riccati galata_models galata_problems
                galata_solvers galata_solver_newton galata_solver_ceres galata_solver_ipopt
                galata_solver_nlopt galata_dispatch galata_analyses galata_validation
                galata_riccati_collections galata_options
  EXPORT galataTargets
  ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
  LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}
  INCLUDES DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
install(TARGETS galata galata-trim RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})

foreach(dir core/include models/include problems/include solvers/include solvers/dispatch/include analyses/include
            validation/include core/robustness/include core/riccati/include validation/riccati/include)
  install(DIRECTORY "${PROJECT_SOURCE_DIR}/${dir}/" DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
endforeach()
install(FILES "${PROJECT_SOURCE_DIR}/models/nt33a/nt33a-fc1.yaml" "${PROJECT_SOURCE_DIR}/models/nt33a/PROVENANCE.md"
        DESTINATION ${CMAKE_INSTALL_DATADIR}/galata/models/nt33a)

install(EXPORT galataTargets NAMESPACE galata:: DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/galata)
configure_package_config_file(cmake/galataConfig.cmake.in "${PROJECT_BINARY_DIR}/galataConfig.cmake"
  INSTALL_DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/galata)
write_basic_package_version_file("${PROJECT_BINARY_DIR}/galataConfigVersion.cmake"
  VERSION ${PROJECT_VERSION} COMPATIBILITY SameMinorVersion)
install(FILES "${PROJECT_BINARY_DIR}/galataConfig.cmake" "${PROJECT_BINARY_DIR}/galataConfigVersion.cmake"
        DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/galata)
