# The CLI's number text: shortest round-trip printing (shortest.hpp) and the record reader
# (fast_number.hpp). Each uses a header-only library where it is found, and is the standard
# <charconv> function without it: the same bytes and values either way, only slower.
#  - Dragonbox (Debian libdragonbox-dev) for printing, laid out as std::to_chars does
#    (src/cli/tests/shortest_test.cpp).
#  - fast_float (Debian libfast-float-dev) for numpy's "%.18e" form, the value of
#    std::from_chars (src/cli/tests/fast_number_test.cpp).
# Defines the INTERFACE target quatregion_cli_numbers, which every target that includes
# record_io.hpp links (the CLI, its unit tests, the record fuzzer). Included by
# src/cli/CMakeLists.txt and fuzz/CMakeLists.txt (a fuzz build has no CLI); include
# directories are copied from the imported targets, so the target works in either directory.
if(TARGET quatregion_cli_numbers)
  return()
endif()
add_library(quatregion_cli_numbers INTERFACE)
# _quatregion_cli_number_library(PACKAGE TARGET MIN_VERSION DEFINE FOUND MISSING): finds the
# header-only PACKAGE (CONFIG mode); when its TARGET is there at MIN_VERSION or later, adds its
# include directories and DEFINE to quatregion_cli_numbers. Sets DEFINE to ON or OFF in the
# caller's scope and prints FOUND (with the version) or MISSING.
function(_quatregion_cli_number_library package target min_version define found missing)
  find_package(${package} CONFIG QUIET)
  if(TARGET ${target} AND ${package}_VERSION VERSION_GREATER_EQUAL ${min_version})
    get_target_property(_include ${target} INTERFACE_INCLUDE_DIRECTORIES)
    target_include_directories(quatregion_cli_numbers SYSTEM INTERFACE ${_include})
    target_compile_definitions(quatregion_cli_numbers INTERFACE ${define})
    set(${define} ON PARENT_SCOPE)
    message(STATUS "quatregion CLI: ${found} ${${package}_VERSION}")
  else()
    set(${define} OFF PARENT_SCOPE)
    message(STATUS "quatregion CLI: ${missing}")
  endif()
endfunction()
_quatregion_cli_number_library(dragonbox dragonbox::dragonbox 1.1 QUATREGION_CLI_DRAGONBOX
  "shortest printing by Dragonbox"
  "Dragonbox not found (libdragonbox-dev): shortest printing by std::to_chars (the same output, slower)")
# fast_float 3.9 is what is tested (Debian 12); compute_float and to_float, the two functions
# fast_number.hpp calls, keep their signatures in the later releases.
_quatregion_cli_number_library(FastFloat FastFloat::fast_float 3.9 QUATREGION_CLI_FAST_FLOAT
  "numpy's %.18e numbers read with fast_float"
  "fast_float not found (libfast-float-dev): numbers read by std::from_chars (the same values, slower)")
