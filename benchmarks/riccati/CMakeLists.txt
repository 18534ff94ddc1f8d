# Riccati benchmarks: CARE/DARE solve times at n = 20..100 against the SB02OD figures in
# docs/adr/0003-riccati-routes.md, and issue 17's 150/300-state CAREs beside their 2n-order
# Schur step (galata::lapack, the step the Hamiltonian route takes).
add_executable(galata_riccati_benchmarks riccati_benchmarks.cpp)
target_link_libraries(galata_riccati_benchmarks PRIVATE
  galata::riccati galata::riccati_collections galata_benchmark_main galata::lapack
  galata::options)
