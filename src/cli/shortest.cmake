# Shortest round-trip printing of the CLI (shortest.hpp): Dragonbox's digits where the library
# is found (Debian libdragonbox-dev, header only), laid out as std::to_chars does; without it
# std::to_chars itself. The same bytes either way (tests/shortest_test.cpp), only faster.
# Defines the INTERFACE target quatregion_cli_shortest, which every target that includes
# record_io.hpp links (the CLI, its shortest test, the record fuzzer). Included by
# src/cli/CMakeLists.txt and fuzz/CMakeLists.txt (a fuzz build has no CLI); the include
# directory is copied from the imported target, so the target works in either directory.
if(TARGET quatregion_cli_shortest)
  return()
endif()
add_library(quatregion_cli_shortest INTERFACE)
find_package(dragonbox CONFIG QUIET)
if(TARGET dragonbox::dragonbox AND dragonbox_VERSION VERSION_GREATER_EQUAL 1.1)
  get_target_property(_quatregion_dragonbox_inc dragonbox::dragonbox INTERFACE_INCLUDE_DIRECTORIES)
  target_include_directories(quatregion_cli_shortest SYSTEM INTERFACE ${_quatregion_dragonbox_inc})
  target_compile_definitions(quatregion_cli_shortest INTERFACE QUATREGION_CLI_DRAGONBOX)
  set(QUATREGION_CLI_DRAGONBOX ON)
  message(STATUS "quatregion CLI: shortest printing by Dragonbox ${dragonbox_VERSION}")
else()
  set(QUATREGION_CLI_DRAGONBOX OFF)
  message(STATUS "quatregion CLI: Dragonbox not found (libdragonbox-dev): shortest printing "
                 "by std::to_chars (the same output, slower)")
endif()
