# galata_add_library(NAME <target> EXPORT_NAME <name>
#                    SOURCES <file>...
#                    [HEADERS_BASE_DIR <include dir>]
#                    [PUBLIC <item>...] [PRIVATE <item>...]
#                    [INTERNAL])
# The stanza every library shares: the target, its alias galata::<name> (also its EXPORT_NAME),
# its public headers (every *.hpp under HEADERS_BASE_DIR) as the target's HEADERS file set,
# whose base directory is its include path, its links, and galata::options privately.
# A library is installed and exported (cmake/GalataInstall.cmake), with its header set,
# unless INTERNAL (test support, the CLI's own library). Every library, internal or not, is
# linked alone by tests/link_alone/. Headers beside the sources (src/, an adaptor's folder)
# are private: they are in no file set and never installed.
function(galata_add_library)
  cmake_parse_arguments(ARG "INTERNAL" "NAME;EXPORT_NAME;HEADERS_BASE_DIR" "SOURCES;PUBLIC;PRIVATE" ${ARGN})
  add_library(${ARG_NAME} ${ARG_SOURCES})
  add_library(galata::${ARG_EXPORT_NAME} ALIAS ${ARG_NAME})
  set_target_properties(${ARG_NAME} PROPERTIES EXPORT_NAME ${ARG_EXPORT_NAME})
  if(ARG_HEADERS_BASE_DIR)
    cmake_path(ABSOLUTE_PATH ARG_HEADERS_BASE_DIR BASE_DIRECTORY "${CMAKE_CURRENT_SOURCE_DIR}")
    file(GLOB_RECURSE headers CONFIGURE_DEPENDS "${ARG_HEADERS_BASE_DIR}/*.hpp")
    target_sources(${ARG_NAME} PUBLIC FILE_SET HEADERS BASE_DIRS "${ARG_HEADERS_BASE_DIR}" FILES ${headers})
  endif()
  target_link_libraries(${ARG_NAME} PUBLIC ${ARG_PUBLIC} PRIVATE ${ARG_PRIVATE} $<BUILD_INTERFACE:galata::options>)
  target_compile_features(${ARG_NAME} PUBLIC cxx_std_20)
  set_property(GLOBAL APPEND PROPERTY GALATA_LIBRARIES ${ARG_NAME})
  if(NOT ARG_INTERNAL)
    set_property(GLOBAL APPEND PROPERTY GALATA_INSTALLED_LIBRARIES ${ARG_NAME})
  endif()
endfunction()
