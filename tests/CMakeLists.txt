# Tests mirror the wings of include/quatregion/: tests/<wing>/<header>_test.cpp (core, paper,
# interop, kinematics, batch), each its own executable and CTest case named <wing>_<header>_test,
# plus packaging and compile-mode checks. tests/support/ holds the shared harness.
find_package(Catch2 REQUIRED)

# Catch2 v2 (Debian 12) needs our own main; v3 ships Catch2WithMain (CLI11's switch).
if(Catch2_VERSION VERSION_LESS 3)
  add_library(quatregion_catch_main STATIC support/catch_main.cpp)
  target_link_libraries(quatregion_catch_main PUBLIC Catch2::Catch2)
  target_compile_features(quatregion_catch_main PUBLIC cxx_std_20)
else()
  add_library(quatregion_catch_main INTERFACE)
  target_link_libraries(quatregion_catch_main INTERFACE Catch2::Catch2WithMain)
  target_compile_definitions(quatregion_catch_main INTERFACE QUATREGION_CATCH3)
endif()
target_include_directories(quatregion_catch_main PUBLIC "${CMAKE_CURRENT_SOURCE_DIR}")
target_compile_definitions(quatregion_catch_main PUBLIC
  QUATREGION_TEST_DATA_DIR="${CMAKE_CURRENT_SOURCE_DIR}/data"
  QUATREGION_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

set(QUATREGION_TEST_WINGS core paper interop kinematics batch io)
set(QUATREGION_TEST_SOURCES "")
foreach(wing IN LISTS QUATREGION_TEST_WINGS)
  file(GLOB _wing_tests CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/${wing}/*_test.cpp")
  list(APPEND QUATREGION_TEST_SOURCES ${_wing_tests})
endforeach()
foreach(src IN LISTS QUATREGION_TEST_SOURCES)
  get_filename_component(_file "${src}" NAME_WE)
  get_filename_component(_dir "${src}" DIRECTORY)
  get_filename_component(_wing "${_dir}" NAME)
  set(name "${_wing}_${_file}")
  add_executable(${name} "${src}")
  target_link_libraries(${name} PRIVATE quatregion::quatregion quatregion_catch_main quatregion_dev_flags)
  add_test(NAME ${name} COMMAND ${name} --rng-seed time)
endforeach()

# Test dependencies of tests/interop/ (Debian libglm-dev, libceres-dev; tools/install_deps.sh
# installs them): the recipes are checked against glm and Ceres themselves when present, and those
# checks are skipped with a message (a Catch WARN at run time) when not. glm is header-only
# (__has_include); Ceres' manifolds need its library.
find_path(QUATREGION_GLM_INCLUDE_DIR glm/glm.hpp)
if(NOT QUATREGION_GLM_INCLUDE_DIR)
  message(STATUS "libglm-dev not found: tests/interop/glm*_test.cpp skip the checks against glm itself")
endif()
find_package(Ceres QUIET)
if(TARGET interop_ceres_test)
  if(Ceres_FOUND)
    target_link_libraries(interop_ceres_test PRIVATE Ceres::ceres)
    target_compile_definitions(interop_ceres_test PRIVATE QUATREGION_HAVE_CERES)
  else()
    message(STATUS "libceres-dev not found: tests/interop/ceres_test.cpp skips the checks against Ceres itself")
  endif()
endif()

# The library never throws: every header compiles with exceptions disabled (fmt's idea).
add_executable(no_exceptions_check support/no_exceptions.cpp)
target_link_libraries(no_exceptions_check PRIVATE quatregion::quatregion quatregion_dev_flags)
target_compile_options(no_exceptions_check PRIVATE -fno-exceptions)
add_test(NAME no_exceptions_check COMMAND no_exceptions_check)

# Packaging: the installed tree (find_package, pkg-config), add_subdirectory, FetchContent, the
# consumer's -Werror header check, and the commands of README.md and docs/.
# The packaging suite (consumers built against the install, pkg-config, add_subdirectory,
# FetchContent, the docs' commands) builds whole projects: it runs once, in the optimised g++
# configuration without sanitizers (the ci preset), where it also checks clang++ as a consumer.
if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU" AND NOT QUATREGION_DEV_SANITIZERS)
  add_subdirectory(packaging)
endif()

# constexpr_test again with run-time STATIC_REQUIRE, to step through a failure in a debugger.
add_executable(constexpr_test_relaxed core/constexpr_test.cpp)
target_link_libraries(constexpr_test_relaxed PRIVATE quatregion::quatregion quatregion_catch_main quatregion_dev_flags)
target_compile_definitions(constexpr_test_relaxed PRIVATE CATCH_CONFIG_RUNTIME_STATIC_REQUIRE)
add_test(NAME constexpr_test_relaxed COMMAND constexpr_test_relaxed)

# Should-not-compile cases (Eigen's failtest idea): each is compiled twice; the OK build must
# succeed and the KO build must fail, so a KO failure is known to be for the right reason.
get_target_property(_qr_eigen_inc Eigen3::Eigen INTERFACE_INCLUDE_DIRECTORIES)
file(GLOB QUATREGION_COMPILE_FAIL CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/compile_fail/*.cpp")
foreach(src IN LISTS QUATREGION_COMPILE_FAIL)
  get_filename_component(name "${src}" NAME_WE)
  set(_cmd "${CMAKE_CXX_COMPILER}" -std=c++20 -fsyntax-only "-I${PROJECT_SOURCE_DIR}/include")
  foreach(inc IN LISTS _qr_eigen_inc)
    list(APPEND _cmd "-isystem" "${inc}")
  endforeach()
  add_test(NAME compile_fail.${name}.ok COMMAND ${_cmd} "${src}")
  add_test(NAME compile_fail.${name}.ko COMMAND ${_cmd} -DQUATREGION_KO "${src}")
  set_tests_properties(compile_fail.${name}.ko PROPERTIES WILL_FAIL TRUE)
endforeach()

# The README's ten-line example is examples/readme_example.cpp, verbatim: build it, run it,
# and check that README.md still contains exactly this file.
add_executable(readme_example "${PROJECT_SOURCE_DIR}/examples/readme_example.cpp")
target_link_libraries(readme_example PRIVATE quatregion::quatregion quatregion_dev_flags)
add_test(NAME readme_example_runs COMMAND readme_example)
set_tests_properties(readme_example_runs PROPERTIES PASS_REGULAR_EXPRESSION "status singular")
add_test(NAME readme_example_in_readme
  COMMAND "${CMAKE_COMMAND}" -DREADME=${PROJECT_SOURCE_DIR}/README.md
          -DSNIPPET=${PROJECT_SOURCE_DIR}/examples/readme_example.cpp
          -P "${CMAKE_CURRENT_SOURCE_DIR}/support/contains_file.cmake")

# Figures the README quotes from programs are their real output (tools/docs/update_readme.py);
# checked in optimised builds, where the study programs take seconds.
find_package(Python3 COMPONENTS Interpreter QUIET)
if(Python3_FOUND AND CMAKE_BUILD_TYPE MATCHES "Rel" AND QUATREGION_BUILD_CLI)
  add_test(NAME readme_generated_blocks
    COMMAND "${Python3_EXECUTABLE}" "${PROJECT_SOURCE_DIR}/tools/docs/update_readme.py"
            --build "${PROJECT_BINARY_DIR}" --check)
endif()

# The benchmark gate's baseline choice (by CPU, then by SIMD level) and its verdicts, on
# synthetic runs (bench/check_ratios.py; no benchmark runs).
if(Python3_FOUND)
  add_test(NAME bench_gate_baselines
    COMMAND "${Python3_EXECUTABLE}" "${CMAKE_CURRENT_SOURCE_DIR}/bench/check_ratios_test.py"
            "${PROJECT_SOURCE_DIR}")
endif()

# The include graph follows docs/architecture.md: the core includes no wing, a wing only the core
# and itself, io/ is the edge, nothing includes src/.
add_test(NAME include_graph
  COMMAND "${CMAKE_COMMAND}" -DINCLUDE_DIR=${PROJECT_SOURCE_DIR}/include
          -P "${CMAKE_CURRENT_SOURCE_DIR}/support/include_graph.cmake")

# The 6DoF example (examples/thrust_missile.cpp): it builds, flies, and writes the flight CSV
# that tools/plots/plot_flight.py reads.
add_executable(thrust_missile "${PROJECT_SOURCE_DIR}/examples/thrust_missile.cpp")
target_link_libraries(thrust_missile PRIVATE quatregion::quatregion quatregion_dev_flags)
add_test(NAME thrust_missile_example_runs COMMAND thrust_missile)
set_tests_properties(thrust_missile_example_runs PROPERTIES PASS_REGULAR_EXPRESSION "^t,x,y,z,qw,qx,qy,qz,roll,pitch,yaw,")
