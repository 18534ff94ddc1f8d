# Riccati benchmarks: CARE/DARE solve times at n = 20..100 against the SB02OD figures in
# docs/adr/0003-riccati-routes.md, and issue 17's 150/300-state CAREs beside their 2n-order
# Schur step (DGEES through LAPACKE, hence the direct link).
add_executable(galata_riccati_benchmarks riccati_benchmarks.cpp)
target_link_libraries(galata_riccati_benchmarks PRIVATE
  galata::riccati galata::riccati_collections benchmark::benchmark PkgConfig::LAPACKE
  galata::options)
