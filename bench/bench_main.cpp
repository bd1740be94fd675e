// main() of quatregion_bench: Google Benchmark's, plus the build's compiler and flags, the
// batch SIMD level and the CPU's family and model in the JSON context (bench/make_table.py
// prints them beside the CPU model; bench/check_ratios.py picks its baseline by level and CPU).
#include <benchmark/benchmark.h>

#include <quatregion/batch.hpp>
#include <string>

#if defined(__x86_64__) || defined(__i386__)
#include <cpuid.h>

#include <cstring>
#endif

namespace {

/// "<vendor> family <F> model <M>" from CPUID leaf 1 (the display family and model, as
/// /proc/cpuinfo prints them), "unknown" off x86. One instruction set level covers CPUs whose
/// ratios differ far beyond the noise (an AVX2 Zen 1, which splits 256-bit operations in two,
/// against a Zen 3), so the gate keeps a baseline per CPU where one was recorded.
std::string cpu_id() {
#if defined(__x86_64__) || defined(__i386__)
  unsigned a = 0, b = 0, c = 0, d = 0;
  if (__get_cpuid(0, &a, &b, &c, &d) == 0) {
    return "unknown";
  }
  char vendor[13] = {};
  std::memcpy(vendor, &b, 4);
  std::memcpy(vendor + 4, &d, 4);
  std::memcpy(vendor + 8, &c, 4);
  if (__get_cpuid(1, &a, &b, &c, &d) == 0) {
    return vendor;
  }
  const unsigned base_family = (a >> 8) & 0xFU, base_model = (a >> 4) & 0xFU;
  const unsigned family = base_family == 0xFU ? base_family + ((a >> 20) & 0xFFU) : base_family;
  const unsigned model = (base_family == 0x6U || base_family == 0xFU)
                             ? base_model + (((a >> 16) & 0xFU) << 4)
                             : base_model;
  return std::string(vendor) + " family " + std::to_string(family) + " model " +
         std::to_string(model);
#else
  return "unknown";
#endif
}

}  // namespace

int main(int argc, char** argv) {
  benchmark::AddCustomContext("quatregion_compiler", QUATREGION_BENCH_COMPILER);
  benchmark::AddCustomContext("quatregion_flags", QUATREGION_BENCH_FLAGS);
  benchmark::AddCustomContext(
      "quatregion_simd_level",
      std::string(quatregion::batch::to_string(quatregion::batch::resolved_level())));
  benchmark::AddCustomContext("quatregion_cpu", cpu_id());
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) {
    return 1;
  }
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
