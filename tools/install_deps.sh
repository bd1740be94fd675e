#!/usr/bin/env bash
# Installs the Debian 12 packages that quatregion's build and every stage of tools/test.sh use.
# This is the one list: .ci/run calls this script too.
# Usage: tools/install_deps.sh [--force]   (as root, or with sudo available)
#   Installs only when a package is missing; --force (or QUATREGION_FORCE_APT=1) always runs
#   apt-get update + install (CI).
set -euo pipefail
# Each package, with what needs it (checked with `dpkg -S` on the files the stages use):
packages=(
  cmake ninja-build            # configure and build (cmake, ctest, ninja)
  g++                          # the main compiler; brings libasan8/libubsan1 for the g++ ASan stage
  clang                        # the clang stage and the fuzzer (clang++)
  libclang-rt-14-dev           # clang's libFuzzer and sanitizer runtimes (libclang_rt.fuzzer/asan)
  llvm                         # llvm-symbolizer: symbolised sanitizer and fuzzer reports
  libeigen3-dev                # the library's one dependency (also eigen3.pc for pkg-config)
  catch2                       # the tests (Catch2 v2)
  libbenchmark-dev             # the benchmarks
  libcli11-dev                 # the CLI
  libdragonbox-dev             # the CLI's shortest number printing (src/cli/shortest.hpp)
  libfast-float-dev            # the CLI's record reader, numpy's %.18e numbers (src/cli/fast_number.hpp)
  libxsimd-dev                 # the SIMD batch kernels and the quatregion::batch component
  pkg-config                   # the pkg-config packaging test (pkgconf)
  git                          # .ci/format.sh and the docs-commands test list the tree's files
  clang-format                 # .ci/format.sh (clang-format 14)
  python3                      # README check, benchmark table, plots, docs-commands test
  python3-venv python3-pip     # venvs: .ci/cmake_min.sh (CMake 3.22 from PyPI), python/run_tests.sh
  python3-dev                  # the Python extension's headers (python/run_tests.sh)
  ca-certificates              # HTTPS to PyPI
  python3-numpy python3-matplotlib  # tools/plots/plot_flight.py (.ci/check_plots.sh, docs)
  libglm-dev libceres-dev      # tests/interop: recipes checked against glm 0.9.9.8 and Ceres 2.1
)
# The web page (web/build.sh, web/tests/run.sh): Emscripten (node-acorn: its linker needs it;
# nodejs: build.sh checks the module's imports with node) and headless Chromium with its
# WebDriver (Selenium itself comes from PyPI into build/web/venv, made by web/tests/run.sh).
packages+=(emscripten node-acorn nodejs chromium chromium-driver)
force=${QUATREGION_FORCE_APT:-0}
if [ "${1:-}" = "--force" ]; then force=1; fi
missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if [ "${#missing[@]}" -eq 0 ] && [ "$force" != 1 ]; then
  exit 0
fi
[ "${#missing[@]}" -eq 0 ] || echo "install_deps: installing ${missing[*]}" >&2
SUDO=""
if [ "$(id -u)" -ne 0 ]; then SUDO=sudo; fi
export DEBIAN_FRONTEND=noninteractive
$SUDO apt-get update
$SUDO apt-get install -y --no-install-recommends "${packages[@]}"
