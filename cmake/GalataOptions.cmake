# Compiler settings shared by every galata target, applied through this interface library.
add_library(galata_options INTERFACE)
add_library(galata::options ALIAS galata_options)
set_target_properties(galata_options PROPERTIES EXPORT_NAME options)

# Determinism (house rule 7): no fused multiply-add contraction, no fast-math. Tests use these
# too, so that a value a test computes rounds as the library's would.
add_library(galata_floating_point INTERFACE)
add_library(galata::floating_point ALIAS galata_floating_point)
set_target_properties(galata_floating_point PROPERTIES EXPORT_NAME floating_point)
target_compile_options(galata_floating_point INTERFACE -ffp-contract=off -fno-fast-math)

target_compile_options(galata_options INTERFACE
  -Wall -Wextra -Wpedantic -Wshadow -Wnon-virtual-dtor -Wold-style-cast -Wcast-align
  -Woverloaded-virtual -Wimplicit-fallthrough)
target_link_libraries(galata_options INTERFACE galata_floating_point)
if(GALATA_WERROR)
  target_compile_options(galata_options INTERFACE -Werror)
endif()

# Third-party headers are included as SYSTEM so their warnings do not fail our build.
