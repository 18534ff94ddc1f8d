add_library(galata_core
  src/atmosphere.cpp
  src/frames.cpp
  src/rigid_body.cpp
  src/newton.cpp
  src/integrators.cpp
  src/jacobian.cpp
  src/errors.cpp
  src/format.cpp
  src/state_space.cpp
  src/modal.cpp
  src/linear_algebra_provider.cpp
)
add_library(galata::core ALIAS galata_core)
set_target_properties(galata_core PROPERTIES EXPORT_NAME core OUTPUT_NAME galata_core)
target_include_directories(galata_core PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(galata_core PUBLIC Eigen3::Eigen PRIVATE $<BUILD_INTERFACE:galata::options>)
target_compile_features(galata_core PUBLIC cxx_std_20)

if(GALATA_BUILD_TESTS)
  add_subdirectory(testing)
  add_subdirectory(tests)
endif()

# Linear-systems analysis, each its own library target on top of galata::core.
add_subdirectory(robustness)  # galata::robustness: frequency response, margins, H-infinity
add_subdirectory(riccati)     # galata::riccati: CARE/DARE, Lyapunov/Stein, LQR
