# Installs the build into a fresh prefix, builds examples/embedding and examples/design-study out
# of tree against it and runs them on the installed NT-33A model; then checks that asking for galata's core alone looks
# for none of the other components' dependencies. Invoked by ctest with -DBUILD_DIR
# -DSOURCE_DIR -DWORK_DIR.
file(REMOVE_RECURSE "${WORK_DIR}")
execute_process(COMMAND ${CMAKE_COMMAND} --install "${BUILD_DIR}" --prefix "${WORK_DIR}/prefix"
                RESULT_VARIABLE rc OUTPUT_QUIET)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "cmake --install failed (${rc})")
endif()

function(build_against_the_package source build)
  execute_process(COMMAND ${CMAKE_COMMAND} -S "${source}" -B "${build}" -G Ninja
                          "-DCMAKE_PREFIX_PATH=${WORK_DIR}/prefix" -DCMAKE_BUILD_TYPE=Release ${ARGN}
                  RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "configuring ${source} against the installed package failed:\n${out}\n${err}")
  endif()
  execute_process(COMMAND ${CMAKE_COMMAND} --build "${build}" RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "building ${source} against the installed package failed:\n${out}\n${err}")
  endif()
endfunction()

build_against_the_package("${SOURCE_DIR}/examples/embedding" "${WORK_DIR}/build")
execute_process(COMMAND "${WORK_DIR}/build/embedding" "${WORK_DIR}/prefix/share/galata/models/nt33a/nt33a-fc1.yaml"
                RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(NOT rc EQUAL 0 OR NOT out MATCHES "alpha [0-9.]+ deg" OR NOT out MATCHES "phase margin [0-9.]+ deg"
   OR NOT out MATCHES "disk margin alpha [0-9.]+")
  message(FATAL_ERROR "the embedding example exited ${rc} and printed:\n${out}\n${err}")
endif()
message(STATUS "embedding example:\n${out}")

# The design study: galata::study's RunStudy with a per-point callback, swept over the centre of
# mass; it names where the bank loop's disk margin falls below the threshold.
build_against_the_package("${SOURCE_DIR}/examples/design-study" "${WORK_DIR}/design-study-build")
execute_process(COMMAND "${WORK_DIR}/design-study-build/design-study" "${WORK_DIR}/prefix/share/galata/models/nt33a/nt33a-fc1.yaml"
                RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(NOT rc EQUAL 0 OR NOT out MATCHES "swept the centre of mass over 51 points"
   OR NOT out MATCHES "disk margin falls below 0.8000 at 0.3[0-9]+ MAC"
   OR NOT out MATCHES "longitudinally unstable from 0.0[5-9] MAC" OR NOT out MATCHES "vanishes at 0.380 MAC")
  message(FATAL_ERROR "the design-study example exited ${rc} and printed:\n${out}\n${err}")
endif()
message(STATUS "design-study example:\n${out}")

# galata::core alone: its package needs Eigen only, so disabling every other dependency's
# search must not matter.
file(WRITE "${WORK_DIR}/core-only/CMakeLists.txt" [=[
cmake_minimum_required(VERSION 3.25)
project(galata_core_only LANGUAGES CXX)
find_package(galata 0.3 REQUIRED COMPONENTS core)
add_executable(atmosphere main.cpp)
target_compile_features(atmosphere PRIVATE cxx_std_20)
target_link_libraries(atmosphere PRIVATE galata::core)
]=])
file(WRITE "${WORK_DIR}/core-only/main.cpp" [=[
#include <cstdio>
#include "galata/core/atmosphere.hpp"
int main() {
  std::printf("temperature_K %.3f\n", galata::ussa1976::At(11000.0).temperature_K);
  return 0;
}
]=])
build_against_the_package("${WORK_DIR}/core-only" "${WORK_DIR}/core-only-build"
  -DCMAKE_DISABLE_FIND_PACKAGE_yaml-cpp=ON -DCMAKE_DISABLE_FIND_PACKAGE_Ceres=ON
  -DCMAKE_DISABLE_FIND_PACKAGE_NLopt=ON -DCMAKE_DISABLE_FIND_PACKAGE_nlohmann_json=ON
  -DCMAKE_DISABLE_FIND_PACKAGE_PkgConfig=ON)
execute_process(COMMAND "${WORK_DIR}/core-only-build/atmosphere" RESULT_VARIABLE rc OUTPUT_VARIABLE out)
if(NOT rc EQUAL 0 OR NOT out MATCHES "temperature_K 216.774")
  message(FATAL_ERROR "the core-only program printed: ${out}")
endif()

# The tools are installed; the adaptors' private headers are not.
foreach(tool galata galata-trim)
  if(NOT EXISTS "${WORK_DIR}/prefix/bin/${tool}")
    message(FATAL_ERROR "${tool} was not installed")
  endif()
endforeach()
file(GLOB_RECURSE adaptor_headers RELATIVE "${WORK_DIR}/prefix/include" "${WORK_DIR}/prefix/include/*/ceres_solver.hpp"
     "${WORK_DIR}/prefix/include/*/ipopt_solver.hpp" "${WORK_DIR}/prefix/include/*/newton_solver.hpp"
     "${WORK_DIR}/prefix/include/*/nlopt_solver.hpp")
if(adaptor_headers)
  message(FATAL_ERROR "adaptor headers were installed: ${adaptor_headers}")
endif()
