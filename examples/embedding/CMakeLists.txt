# A design study's smallest use of galata: built OUT OF TREE against the installed package,
# asking only for the component it uses (and so only for the dependencies that one needs).
cmake_minimum_required(VERSION 3.25)
project(galata_embedding LANGUAGES CXX)
find_package(galata 0.3 REQUIRED COMPONENTS analyses)
add_executable(embedding main.cpp)
target_compile_features(embedding PRIVATE cxx_std_20)
target_link_libraries(embedding PRIVATE galata::analyses)
