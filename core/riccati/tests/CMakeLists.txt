galata_add_test(NAME galata_riccati_unit_tests LABEL unit
  SOURCES lyapunov_test.cpp care_test.cpp dare_test.cpp residual_test.cpp lqr_test.cpp
          options_test.cpp schur_form_test.cpp extreme_scale_test.cpp
  LIBS galata::riccati galata::lapack)
# schur_form_test.cpp checks the Schur forms behind every route (galata::lapack), in the
# standardised form the routes' reordering needs.
target_include_directories(galata_riccati_unit_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/../src)
galata_add_test(NAME galata_riccati_property_tests LABEL property
  SOURCES riccati_property_test.cpp
  LIBS galata::riccati)
galata_add_test(NAME galata_riccati_determinism_tests LABEL determinism
  SOURCES determinism_test.cpp
  LIBS galata::riccati)
