// Where and when each piece of a threaded batch call runs (docs/benchmarks.md, round 2, sixth
// pass): N = 1e7 quat -> Euler f64 on 2 threads, the call cut by the library's own
// batch_parallel, each piece timed and its CPU recorded.
//   thread_pieces [CALLS]         back-to-back 2-thread calls (default 6)
//   thread_pieces [CALLS] cold    each 2-thread call right after a 1-thread call, as in the
//                                 suite's batch_mt rows at --benchmark_min_time=0.05
// One line per call: its wall time, then per piece its first element, start and end (ms from
// the call's start) and the CPU it ran on (Linux; -1 elsewhere).
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <mutex>
#include <quatregion/batch.hpp>
#include <random>
#include <span>
#include <vector>
#if defined(__linux__)
#include <sched.h>
#endif

using namespace quatregion;
using clock_type = std::chrono::steady_clock;

namespace {

int cpu_now() noexcept {
#if defined(__linux__)
  return sched_getcpu();
#else
  return -1;
#endif
}

struct piece {
  std::size_t begin;
  double start_ms;
  double end_ms;
  int cpu;
};

}  // namespace

int main(int argc, char** argv) {
  const int calls = argc > 1 ? std::max(1, std::atoi(argv[1])) : 6;
  const bool cold = argc > 2 && std::strcmp(argv[2], "cold") == 0;
  const std::size_t n = 10000000;
  std::mt19937_64 g(20241222);
  std::normal_distribution<double> d;
  std::vector<quaterniond> q(n);
  for (auto& e : q) {
    e = normalized(quaterniond::wxyz(d(g), d(g), d(g), d(g)));
  }
  std::vector<euler_angles<double>> out(n);
  std::vector<euler_status> st(n);
  const euler_convention conv = parse_convention("ZYX").value();
  const batch::thread_limit two(2);
  for (int c = 0; c < calls; ++c) {
    if (cold) {
      const batch::thread_limit one(1);
      batch::to_euler(std::span<const quaterniond>(q), conv, std::span(out), std::span(st));
    }
    std::vector<piece> pieces;
    std::mutex m;
    const auto t0 = clock_type::now();
    const auto ms = [&t0] {
      return std::chrono::duration<double, std::milli>(clock_type::now() - t0).count();
    };
    detail::batch_parallel(n, [&](std::size_t b, std::size_t e) noexcept {
      const double start = ms();
      const int cpu = cpu_now();
      // A call from inside a piece runs serially on this thread (no nesting).
      batch::to_euler(std::span<const quaterniond>(q).subspan(b, e - b), conv,
                      std::span(out).subspan(b, e - b), std::span(st).subspan(b, e - b));
      const double end = ms();
      const std::lock_guard<std::mutex> lk(m);
      pieces.push_back({b, start, end, cpu});
    });
    const double total = ms();
    std::sort(pieces.begin(), pieces.end(),
              [](const piece& a, const piece& b) { return a.start_ms < b.start_ms; });
    std::printf("call %2d: %6.1f ms |", c, total);
    for (const piece& p : pieces) {
      std::printf(" @%zu %.2f-%.1f cpu %d |", p.begin, p.start_ms, p.end_ms, p.cpu);
    }
    std::printf("\n");
  }
  return 0;
}
