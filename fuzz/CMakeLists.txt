# libFuzzer targets (clang only): configure with -DQUATREGION_BUILD_FUZZERS=ON and clang++,
# or run .ci/fuzz.sh SECONDS. One target per entry-point family; each has its committed
# seed corpus in fuzz/corpus/<name>/ (<name> = the target without "_fuzzer"), replayed as a
# CTest case when tests are built too, and run for a bounded time by .ci/fuzz.sh.
#   record      the CLI's record layer and core-command kernels (src/cli)
#   quaternion  quaternion -> Euler / matrix, scalar and batch at every level
#   euler       Euler -> quaternion / matrix, Euler -> Euler, scalar and batch
#   matrix      matrix -> quaternion / Euler, validate, normalized_dcm, batch
#   classify    classify / classify_relative (paper/region.hpp)
#   simulate    the simulate configuration and flights (kinematics/missile.hpp)
if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
  message(FATAL_ERROR "QUATREGION_BUILD_FUZZERS needs clang (libFuzzer): "
                      "configure with -DCMAKE_CXX_COMPILER=clang++, or use .ci/fuzz.sh")
endif()

add_custom_target(quatregion_fuzzers)

# quatregion_add_fuzzer(<name>_fuzzer <source>): the target, its sanitizers (ASan, UBSan with
# float-cast-overflow, which -fsanitize=undefined leaves out in GCC and names explicitly here),
# the batch component when it exists (so every dispatch level is exercised), and the replay test.
function(quatregion_add_fuzzer target source)
  add_executable(${target} ${source})
  target_link_libraries(${target} PRIVATE quatregion::quatregion
                        $<TARGET_NAME_IF_EXISTS:quatregion_batch>)
  if(TARGET quatregion_dev_flags)
    target_link_libraries(${target} PRIVATE quatregion_dev_flags)
  endif()
  target_compile_options(${target} PRIVATE
    -fsanitize=fuzzer,address,undefined,float-cast-overflow -fno-sanitize-recover=all
    -fno-omit-frame-pointer -g)
  target_link_options(${target} PRIVATE -fsanitize=fuzzer,address,undefined,float-cast-overflow)
  add_dependencies(quatregion_fuzzers ${target})
  string(REGEX REPLACE "_fuzzer$" "" _corpus "${target}")
  # Replaying the seed corpus is a quick regression test (no new inputs are generated).
  if(QUATREGION_BUILD_TESTS)
    add_test(NAME fuzz.${_corpus}_corpus
             COMMAND ${target} -runs=0 "${CMAKE_CURRENT_SOURCE_DIR}/corpus/${_corpus}")
    set_tests_properties(fuzz.${_corpus}_corpus PROPERTIES LABELS fuzz TIMEOUT 300)
  endif()
endfunction()

quatregion_add_fuzzer(record_fuzzer record_fuzzer.cpp)
target_include_directories(record_fuzzer PRIVATE "${PROJECT_SOURCE_DIR}/src/cli")
# The CLI's number text (Dragonbox and fast_float where found), which the fuzzer compares
# with std::to_chars byte for byte and with the library's own tokenizer.
include("${PROJECT_SOURCE_DIR}/src/cli/numbers.cmake")
target_link_libraries(record_fuzzer PRIVATE quatregion_cli_numbers)

foreach(_family quaternion euler matrix classify simulate)
  quatregion_add_fuzzer(${_family}_fuzzer ${_family}_fuzzer.cpp)
endforeach()
