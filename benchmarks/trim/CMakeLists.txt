add_executable(galata_trim_benchmarks trim_benchmarks.cpp)
target_link_libraries(galata_trim_benchmarks PRIVATE galata::analyses galata_benchmark_main galata::options)
target_compile_definitions(galata_trim_benchmarks PRIVATE GALATA_NT33A_MODEL="${PROJECT_SOURCE_DIR}/models/nt33a/nt33a-fc1.yaml")
