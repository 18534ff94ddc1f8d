# Test support shared by every module's tests: norm-aware matrix comparison and the paths of
# the project's own reference files (never the workplace's shared folder).
galata_add_library(NAME galata_testing EXPORT_NAME testing HEADERS_BASE_DIR include INTERNAL
  SOURCES src/matrix_compare.cpp
  PUBLIC Eigen3::Eigen GTest::gtest GTest::gtest_main)
target_compile_definitions(galata_testing PUBLIC
  GALATA_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  GALATA_BINARY_DIR="${PROJECT_BINARY_DIR}")
