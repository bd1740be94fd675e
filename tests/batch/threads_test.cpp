// Threaded batch calls (batch/threads.hpp): results bit-identical for every thread count and
// level, including the lanes recomputed by the scalar path at piece boundaries; the thread
// count's precedence (thread_limit > set_num_threads > QUATREGION_NUM_THREADS > cores); nested
// and concurrent calls run serially instead of oversubscribing.
#include <algorithm>
#include <atomic>
#include <chrono>
#include <cstring>
#include <limits>
#include <mutex>
#include <quatregion/batch.hpp>
#include <thread>
#include <utility>
#include <vector>

#include "support/catch.hpp"
#include "support/random.hpp"

using namespace quatregion;

namespace {

template <class A>
bool same_bits(const std::vector<A>& a, const std::vector<A>& b) {
  return a.size() == b.size() &&
         (a.empty() || std::memcmp(a.data(), b.data(), a.size() * sizeof(A)) == 0);
}

/// Enough elements for several pieces, with scalar-path lanes around every multiple of 64
/// (where the span is cut) and in the tail.
template <class T>
std::vector<quaternion<T>> big_input(std::size_t n, std::mt19937_64& g) {
  std::vector<quaternion<T>> q(n);
  for (auto& e : q) {
    e = test::random_unit_quaternion<T>(g);
  }
  const T nan = std::numeric_limits<T>::quiet_NaN();
  for (std::size_t i = 63; i + 2 < n; i += 64 * 97) {
    q[i] = quaternion<T>::wxyz(T(0), T(0), T(0), T(0));
    q[i + 1] = quaternion<T>::wxyz(nan, T(0), T(0), T(0));
    q[i + 2] = quaternion<T>::wxyz(T(1e-30), T(0), T(1e-30), T(0));
  }
  q[n - 1] = quaternion<T>::wxyz(T(0), T(0), T(0), T(0));
  return q;
}

template <class T>
struct outputs {
  std::vector<euler_angles<T>> angles;
  std::vector<euler_status> status;
  std::vector<T> distance;
  std::vector<quaternion<T>> quats;
  std::vector<batch::quaternion_xyzw<T>> quats_xyzw;
  std::vector<euler_angles<T>> converted;
  std::vector<matrix3<T>> matrices;
  std::vector<quaternion<T>> from_matrices;
  std::vector<vector3<T>> rotated_one, rotated_each;
};

template <class T>
outputs<T> run_all(const std::vector<quaternion<T>>& q, const std::vector<quaternion<T>>& unit,
                   const std::vector<vector3<T>>& v, simd_level level) {
  const std::size_t n = q.size();
  const euler_convention conv = parse_convention("ZYX").value();
  const euler_convention conv2 = parse_convention("zxz").value();
  outputs<T> o;
  o.angles.resize(n);
  o.status.resize(n);
  o.distance.resize(n);
  REQUIRE(batch::to_euler(std::span<const quaternion<T>>(q), conv, o.angles, o.status, o.distance,
                          {}, level) == n);
  o.quats.resize(n);
  o.quats_xyzw.resize(n);
  REQUIRE(batch::to_quaternion(std::span<const euler_angles<T>>(o.angles), conv, std::span(o.quats),
                               level) == n);
  REQUIRE(batch::to_quaternion(std::span<const euler_angles<T>>(o.angles), conv,
                               std::span(o.quats_xyzw), level) == n);
  o.converted.resize(n);
  REQUIRE(batch::convert(std::span<const euler_angles<T>>(o.angles), conv, conv2,
                         std::span(o.converted), {}, {}, {}, level) == n);
  o.matrices.resize(n);
  REQUIRE(batch::to_matrix(std::span<const quaternion<T>>(unit), std::span(o.matrices), level) ==
          n);
  o.from_matrices.resize(n);
  REQUIRE(batch::to_quaternion(std::span<const matrix3<T>>(o.matrices), std::span(o.from_matrices),
                               level) == n);
  o.rotated_one.resize(n);
  o.rotated_each.resize(n);
  REQUIRE(batch::rotate(unit[5], std::span<const vector3<T>>(v), std::span(o.rotated_one), level) ==
          n);
  REQUIRE(batch::rotate(std::span<const quaternion<T>>(unit), std::span<const vector3<T>>(v),
                        std::span(o.rotated_each), level) == n);
  return o;
}

template <class T>
void require_same(const outputs<T>& a, const outputs<T>& b) {
  CHECK(same_bits(a.angles, b.angles));
  CHECK(same_bits(a.status, b.status));
  CHECK(same_bits(a.distance, b.distance));
  CHECK(same_bits(a.quats, b.quats));
  CHECK(same_bits(a.quats_xyzw, b.quats_xyzw));
  CHECK(same_bits(a.converted, b.converted));
  CHECK(same_bits(a.matrices, b.matrices));
  CHECK(same_bits(a.from_matrices, b.from_matrices));
  CHECK(same_bits(a.rotated_one, b.rotated_one));
  CHECK(same_bits(a.rotated_each, b.rotated_each));
}

}  // namespace

TEST_CASE("thread count precedence", "[batch][threads]") {
  const unsigned base = batch::num_threads();
  CHECK(base >= 1);
  batch::set_num_threads(3);
  CHECK(batch::num_threads() == 3);
  {
    batch::thread_limit one(1);
    CHECK(batch::num_threads() == 1);
    {
      batch::thread_limit five(5);
      CHECK(batch::num_threads() == 5);
    }
    CHECK(batch::num_threads() == 1);
  }
  CHECK(batch::num_threads() == 3);
  std::thread([] { CHECK(batch::num_threads() == 3); }).join();  // per process
  {
    batch::thread_limit one(1);
    std::thread([] { CHECK(batch::num_threads() == 3); }).join();  // per thread
  }
  batch::set_num_threads(100000);
  CHECK(batch::num_threads() == batch::max_threads);
  batch::set_num_threads(0);
  CHECK(batch::num_threads() == base);
}

TEMPLATE_TEST_CASE("threaded batch results are bit-identical for every thread count",
                   "[batch][threads]", float, double) {
  using T = TestType;
  auto g = test::make_engine(51);
  const std::size_t n = 5 * batch::parallel_min_elements + 333;
  const std::vector<quaternion<T>> q = big_input<T>(n, g);
  std::vector<quaternion<T>> unit(n);
  std::vector<vector3<T>> v(n);
  for (std::size_t i = 0; i < n; ++i) {
    unit[i] = test::random_unit_quaternion<T>(g);
    v[i] = vector3<T>(T(i % 7) - T(3), T(0.5), T(i % 3));
  }
  for (simd_level level : {simd_level::automatic, simd_level::scalar, simd_level::sse2,
                           simd_level::avx2, simd_level::avx512}) {
    INFO("level " << batch::to_string(level));
    outputs<T> serial;
    {
      batch::thread_limit one(1);
      serial = run_all(q, unit, v, level);
    }
    for (unsigned t : {2U, 3U, 4U, 7U}) {
      INFO("threads " << t);
      batch::thread_limit lim(t);
      require_same(serial, run_all(q, unit, v, level));
    }
  }
}

TEST_CASE("nested and concurrent batch calls stay correct and do not oversubscribe",
          "[batch][threads]") {
  auto g = test::make_engine(52);
  const std::size_t n = 4 * batch::parallel_min_elements;
  const std::vector<quaternion<double>> q = big_input<double>(n, g);
  const euler_convention conv = parse_convention("xyz").value();
  std::vector<euler_angles<double>> ref(n);
  {
    batch::thread_limit one(1);
    batch::to_euler(std::span<const quaternion<double>>(q), conv, std::span(ref));
  }
  batch::thread_limit four(4);
  // Nested: a call made from inside a piece (on a pool worker or the caller) runs serially.
  std::atomic<int> nested_ok{0};
  std::atomic<int> pieces{0};
  std::vector<euler_angles<double>> out(n);
  detail::batch_parallel(n, [&](std::size_t b, std::size_t e) noexcept {
    pieces.fetch_add(1);
    const std::size_t k = batch::to_euler(std::span<const quaternion<double>>(q).subspan(b, e - b),
                                          conv, std::span(out).subspan(b, e - b));
    nested_ok.fetch_add(k == e - b ? 1 : 0);
  });
  CHECK(pieces.load() == 4);
  CHECK(nested_ok.load() == 4);
  CHECK(same_bits(out, ref));
  // Concurrent callers: one gets the pool, the others run on their own thread.
  std::vector<std::vector<euler_angles<double>>> outs(3, std::vector<euler_angles<double>>(n));
  std::vector<std::thread> callers;
  for (auto& o : outs) {
    callers.emplace_back([&q, &o, conv] {
      for (int r = 0; r < 5; ++r) {
        batch::to_euler(std::span<const quaternion<double>>(q), conv, std::span(o));
      }
    });
  }
  for (auto& t : callers) {
    t.join();
  }
  for (const auto& o : outs) {
    CHECK(same_bits(o, ref));
  }
}

TEST_CASE("threads claim pieces in turn: a held-up thread does not hold the others' pieces",
          "[batch][threads]") {
  // 2 threads and a span of 16 minimum pieces: 2 * pieces_per_thread pieces, cut at multiples
  // of 64, covering the span once. The caller's first piece (the one at 0) waits until every
  // other piece has been run: only the worker can run them, so it must claim past its share.
  // (A wait bounded at 60 s, so that a regression fails instead of hanging.)
  const std::size_t n = 16 * batch::parallel_min_elements + 100;
  const unsigned parts = 2 * batch::pieces_per_thread;
  {  // first grow the pool past 2 threads: its spare workers must stay out of the call below
    batch::thread_limit five(5);
    detail::batch_parallel(n, [](std::size_t, std::size_t) noexcept {});
  }
  batch::thread_limit two(2);
  std::atomic<unsigned> others{0};
  std::atomic<bool> waited_out{false};
  std::vector<std::size_t> begin_of;
  std::vector<std::size_t> end_of;
  std::vector<std::thread::id> who;
  std::mutex m;
  detail::batch_parallel(n, [&](std::size_t b, std::size_t e) noexcept {
    if (b == 0) {
      const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(60);
      while (others.load() + 1 < parts) {
        if (std::chrono::steady_clock::now() > deadline) {
          waited_out = true;
          break;
        }
        std::this_thread::yield();
      }
    } else {
      others.fetch_add(1);
    }
    const std::lock_guard<std::mutex> lk(m);
    begin_of.push_back(b);
    end_of.push_back(e);
    who.push_back(std::this_thread::get_id());
  });
  CHECK_FALSE(waited_out.load());
  REQUIRE(begin_of.size() == parts);
  std::vector<std::pair<std::size_t, std::size_t>> pieces;
  for (std::size_t i = 0; i < begin_of.size(); ++i) {
    pieces.emplace_back(begin_of[i], end_of[i]);
  }
  std::sort(pieces.begin(), pieces.end());
  std::size_t at = 0;
  for (const auto& [b, e] : pieces) {
    CHECK(b == at);
    CHECK(b % 64 == 0);
    CHECK(e > b);
    at = e;
  }
  CHECK(at == n);
  std::sort(who.begin(), who.end());
  CHECK(std::unique(who.begin(), who.end()) - who.begin() == 2);  // no more threads than asked
  // Every thread gets the same number of pieces, each at least parallel_min_elements.
  const auto count = [](std::size_t len) {
    std::atomic<unsigned> k{0};
    std::atomic<std::size_t> smallest{len};
    detail::batch_parallel(len, [&](std::size_t b, std::size_t e) noexcept {
      k.fetch_add(1);
      for (std::size_t cur = smallest.load();
           e - b < cur && !smallest.compare_exchange_weak(cur, e - b);) {
      }
    });
    CHECK(smallest.load() >= batch::parallel_min_elements);
    return k.load();
  };
  CHECK(count(2 * batch::parallel_min_elements - 1) == 1);
  CHECK(count(3 * batch::parallel_min_elements) == 2);  // not 3: one thread would take two
  CHECK(count(5 * batch::parallel_min_elements) == 4);
  CHECK(count(100 * batch::parallel_min_elements) == 2 * batch::pieces_per_thread);
}

#if defined(__unix__)
#include <sys/wait.h>
#include <unistd.h>

TEST_CASE("a child of fork() runs batch calls serially instead of waiting for lost workers",
          "[batch][threads]") {
  auto g = test::make_engine(53);
  const std::size_t n = 4 * batch::parallel_min_elements;
  const std::vector<quaternion<double>> q = big_input<double>(n, g);
  const euler_convention conv = parse_convention("ZYX").value();
  std::vector<euler_angles<double>> ref(n);
  {
    batch::thread_limit two(2);  // the pool's workers start in this (parent) process
    batch::to_euler(std::span<const quaternion<double>>(q), conv, std::span(ref));
  }
  const pid_t pid = ::fork();
  REQUIRE(pid >= 0);
  if (pid == 0) {
    ::alarm(60);  // a hang fails the test instead of stalling it
    batch::thread_limit two(2);
    std::vector<euler_angles<double>> out(n);
    batch::to_euler(std::span<const quaternion<double>>(q), conv, std::span(out));
    ::_exit(same_bits(out, ref) ? 0 : 1);
  }
  int status = 0;
  REQUIRE(::waitpid(pid, &status, 0) == pid);
  CHECK(WIFEXITED(status));
  CHECK(WEXITSTATUS(status) == 0);
}
#endif
