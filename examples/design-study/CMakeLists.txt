# A design study embedded in a program of its own: built OUT OF TREE against the installed
# package (examples/embedding/check_install.cmake builds and runs it), asking for galata::study.
cmake_minimum_required(VERSION 3.25)
project(galata_design_study LANGUAGES CXX)
find_package(galata 0.3 REQUIRED COMPONENTS study)
add_executable(design-study main.cpp)
target_compile_features(design-study PRIVATE cxx_std_20)
target_link_libraries(design-study PRIVATE galata::study)
