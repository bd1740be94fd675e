# The quatregion command-line tool. Every cmd_<name>.cpp is a subcommand (listed in
# commands.def); the shared parts are named for
# their concept: options.cpp (option glue; the pattern of a command is at the top of
# options.hpp), format.cpp (output formats), stream.cpp (the threaded record pipeline),
# files.cpp (inputs, outputs through a temporary file), document.cpp (document output).
find_package(CLI11 REQUIRED)

file(GLOB QUATREGION_CLI_COMMANDS CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/cmd_*.cpp")
add_executable(quatregion_cli main.cpp options.cpp format.cpp files.cpp stream.cpp document.cpp
               ${QUATREGION_CLI_COMMANDS})
set_target_properties(quatregion_cli PROPERTIES OUTPUT_NAME quatregion)
target_include_directories(quatregion_cli PRIVATE "${CMAKE_CURRENT_SOURCE_DIR}")
find_package(Threads REQUIRED)
target_link_libraries(quatregion_cli PRIVATE quatregion::quatregion CLI11::CLI11 Threads::Threads)
if(TARGET quatregion_dev_flags)
  target_link_libraries(quatregion_cli PRIVATE quatregion_dev_flags)
endif()
# The batch conversions (kernels.hpp) run through the runtime-dispatched SIMD component
# quatregion_batch of cmake/batch.cmake when it exists (xsimd found, top-level build). It is
# created at the end of the top-level configure (cmake_language(DEFER)), hence the generator
# expression; without it batch.hpp compiles its kernels inline or runs its scalar loop.
target_link_libraries(quatregion_cli PRIVATE $<TARGET_NAME_IF_EXISTS:quatregion_batch>)

# Number text: Dragonbox and fast_float where found, else <charconv> (numbers.cmake).
include("${CMAKE_CURRENT_SOURCE_DIR}/numbers.cmake")
target_link_libraries(quatregion_cli PRIVATE quatregion_cli_numbers)

# Installed as a program, deliberately outside the library's export set (consumers of
# quatregion::quatregion never need CLI11).
install(TARGETS quatregion_cli RUNTIME)

if(QUATREGION_BUILD_TESTS)
  add_subdirectory(tests)
endif()
