# galata::models: aircraft models (templated physics) and the strict file loaders.
add_library(galata_models
  src/aircraft_model.cpp
  src/model_file.cpp
  src/yaml_reader.cpp
  src/yaml_document.cpp
)
add_library(galata::models ALIAS galata_models)
set_target_properties(galata_models PROPERTIES EXPORT_NAME models)
target_include_directories(galata_models PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(galata_models PUBLIC galata::core PRIVATE yaml-cpp $<BUILD_INTERFACE:galata::options>)

if(GALATA_BUILD_TESTS)
  add_subdirectory(tests)
endif()
