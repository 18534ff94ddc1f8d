# Speed and memory targets live here (Google Benchmark), never in timed unit tests.
add_subdirectory(support)
add_subdirectory(trim)
add_subdirectory(robustness)
add_subdirectory(riccati)
add_subdirectory(simulation)
add_subdirectory(study)
