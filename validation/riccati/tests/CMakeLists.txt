galata_add_test(NAME galata_riccati_collections_unit_tests LABEL unit
  SOURCES data_file_test.cpp definitions_test.cpp weakly_controllable_test.cpp
  LIBS galata::riccati_collections)
galata_add_test(NAME galata_riccati_validation_tests LABEL validation TIMEOUT 1200
  SOURCES validation_support.cpp carex_validation_test.cpp darex_validation_test.cpp
          benchmark_report_test.cpp large_care_validation_test.cpp
  LIBS galata::riccati_collections)
