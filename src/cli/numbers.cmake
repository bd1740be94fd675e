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
find_package(dragonbox CONFIG QUIET)
if(TARGET dragonbox::dragonbox AND dragonbox_VERSION VERSION_GREATER_EQUAL 1.1)
  get_target_property(_quatregion_dragonbox_inc dragonbox::dragonbox INTERFACE_INCLUDE_DIRECTORIES)
  target_include_directories(quatregion_cli_numbers SYSTEM INTERFACE ${_quatregion_dragonbox_inc})
  target_compile_definitions(quatregion_cli_numbers INTERFACE QUATREGION_CLI_DRAGONBOX)
  set(QUATREGION_CLI_DRAGONBOX ON)
  message(STATUS "quatregion CLI: shortest printing by Dragonbox ${dragonbox_VERSION}")
else()
  set(QUATREGION_CLI_DRAGONBOX OFF)
  message(STATUS "quatregion CLI: Dragonbox not found (libdragonbox-dev): shortest printing "
                 "by std::to_chars (the same output, slower)")
endif()
# fast_float_VERSION: 3.9 is what is tested (Debian 12); compute_float and to_float, the two
# functions fast_number.hpp calls, keep their signatures in the later releases.
find_package(FastFloat CONFIG QUIET)
if(TARGET FastFloat::fast_float AND FastFloat_VERSION VERSION_GREATER_EQUAL 3.9)
  get_target_property(_quatregion_fast_float_inc FastFloat::fast_float INTERFACE_INCLUDE_DIRECTORIES)
  target_include_directories(quatregion_cli_numbers SYSTEM INTERFACE ${_quatregion_fast_float_inc})
  target_compile_definitions(quatregion_cli_numbers INTERFACE QUATREGION_CLI_FAST_FLOAT)
  set(QUATREGION_CLI_FAST_FLOAT ON)
  message(STATUS "quatregion CLI: numpy's %.18e numbers read with fast_float ${FastFloat_VERSION}")
else()
  set(QUATREGION_CLI_FAST_FLOAT OFF)
  message(STATUS "quatregion CLI: fast_float not found (libfast-float-dev): numbers read by "
                 "std::from_chars (the same values, slower)")
endif()
