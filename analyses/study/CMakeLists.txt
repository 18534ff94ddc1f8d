# galata::study: design studies over the point pipeline (study files, the sweep, the pool of
# threads, record files that survive a crash, merging shards).
galata_add_library(NAME galata_study EXPORT_NAME study HEADERS_BASE_DIR include
  SOURCES src/study_file.cpp src/run_study.cpp src/records.cpp src/report.cpp
  PUBLIC galata::analyses galata::models galata::simulation nlohmann_json::nlohmann_json
  PRIVATE galata::reporting yaml-cpp Threads::Threads)
# The strict YAML reader of the model files (models/src), shared with the scenario loader.
target_include_directories(galata_study PRIVATE ${PROJECT_SOURCE_DIR}/models/src)

if(GALATA_BUILD_TESTS)
  galata_add_test(NAME galata_study_tests LABEL unit
    SOURCES tests/study_test.cpp
    LIBS galata::study)
endif()
