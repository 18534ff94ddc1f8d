add_library(galata_benchmark_main STATIC benchmark_main.cpp)
target_link_libraries(galata_benchmark_main PUBLIC benchmark::benchmark PRIVATE galata::core galata::options)
