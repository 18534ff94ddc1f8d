# The Riccati solvers validated against the CAREX/DAREX collections (galata::riccati_collections,
# core/riccati_collections/): every example solved or refused as the mathematics requires, the
# routes agreeing, the benchmark report free of unexpected outcomes, the large CAREs.
galata_add_test(NAME galata_riccati_validation_tests LABEL validation TIMEOUT 1200
  SOURCES validation_support.cpp carex_validation_test.cpp darex_validation_test.cpp
          benchmark_report_test.cpp large_care_validation_test.cpp
  LIBS galata::riccati_collections)
