// Conversions, timed in one binary so every ratio is a same-run ratio:
//   BM_<conversion>/<impl>/<type>/<sequence>/<N>
//   conversion: quat2euler, euler2quat, quat2matrix, matrix2quat
//   impl: eigen (Eigen 3.4's own route), scalar (quatregion's scalar functions in a loop),
//         batch (quatregion::batch, runtime-dispatched SIMD), fastmath (the plain scalar loop
//         compiled with -ffast-math, fastmath_loop.cpp)
//         batch_xyzw (the same batch call on scalar-last quaternion_xyzw records),
//         copy (quat <-> matrix only: the same records read and written with no arithmetic,
//         the memory floor of these rows),
//         batch_mt (the batch call on every core, batch::num_threads(); the batch rows run on
//         one thread, batch::thread_limit(1))
//   N: 4096 (cache resident) and 1000000, 10000000 for the threading rows. Items = conversions.
// Every output is written once before the timed loop (Eigen's matrices and vectors would
// otherwise leave a fresh vector's pages unmapped): with --benchmark_min_time=0.05 an N = 1e6
// row runs one or two iterations, and the page faults of the first swung its ratios 0.4-2.6x.
// Rotating vectors: BM_rotate/<impl>/<type>/<N>, impl one of
//   scalar (rotate(q, v) per vector), eigen (Eigen's q * v per vector), eigen_matrix (Eigen's
//   best route for one rotation: R = q.toRotationMatrix() once, then R * V on the 3 x N map),
//   batch (batch::rotate(q, V)); and vector i by quaternion i: scalar_each, eigen_each
//   (q[i] * v[i]), batch_each (batch::rotate(Q, V)); copy, the memory floor of one rotation
//   (the vectors memcpy'd).
#include <benchmark/benchmark.h>

#include <Eigen/Geometry>
#include <cstddef>
#include <cstring>
#include <map>
#include <quatregion/batch.hpp>
#include <random>
#include <string>
#include <vector>

#include "fastmath_loop.hpp"

namespace qr = quatregion;

namespace {

template <class T>
const std::vector<qr::quaternion<T>>& quats(std::size_t n) {
  static std::map<std::size_t, std::vector<qr::quaternion<T>>> cache;
  auto& v = cache[n];
  if (v.empty()) {
    std::mt19937_64 g(20240611);
    std::normal_distribution<double> d;
    v.resize(n);
    for (auto& q : v) {
      q = qr::normalized(qr::quaternion<double>::wxyz(d(g), d(g), d(g), d(g))).template cast<T>();
    }
  }
  return v;
}

template <class T>
const std::vector<qr::euler_angles<T>>& angles(std::size_t n) {
  static std::map<std::size_t, std::vector<qr::euler_angles<T>>> cache;
  auto& v = cache[n];
  if (v.empty()) {
    std::mt19937_64 g(7);
    std::uniform_real_distribution<double> u(-3.1, 3.1);
    v.resize(n);
    for (auto& e : v) e = {T(u(g)), T(u(g) / 2), T(u(g))};
  }
  return v;
}

template <class T>
const std::vector<qr::matrix3<T>>& matrices(std::size_t n) {
  static std::map<std::size_t, std::vector<qr::matrix3<T>>> cache;
  auto& v = cache[n];
  if (v.empty()) {
    const auto& q = quats<T>(n);
    v.resize(n);
    for (std::size_t i = 0; i < n; ++i) v[i] = qr::to_matrix(q[i]);
  }
  return v;
}

template <class T>
const char* type_name() {
  return sizeof(T) == 8 ? "f64" : "f32";
}

template <class T>
using equat = Eigen::Quaternion<T>;

template <class T>
Eigen::Matrix<T, 3, 1> unit(int a) {
  return Eigen::Matrix<T, 3, 1>::Unit(a);
}

template <class T>
const std::vector<qr::vector3<T>>& vectors(std::size_t n) {
  static std::map<std::size_t, std::vector<qr::vector3<T>>> cache;
  auto& v = cache[n];
  if (v.empty()) {
    std::mt19937_64 g(99);
    std::uniform_real_distribution<double> u(-10, 10);
    v.resize(n);
    for (auto& e : v) e = qr::vector3<T>(T(u(g)), T(u(g)), T(u(g)));
  }
  return v;
}

template <class T>
std::vector<qr::batch::quaternion_xyzw<T>> as_xyzw(const std::vector<qr::quaternion<T>>& q) {
  std::vector<qr::batch::quaternion_xyzw<T>> r(q.size());
  for (std::size_t i = 0; i < q.size(); ++i) r[i] = qr::batch::quaternion_xyzw<T>::from(q[i]);
  return r;
}

template <class T>
const std::vector<qr::batch::quaternion_xyzw<T>>& quats_xyzw(std::size_t n) {
  static std::map<std::size_t, std::vector<qr::batch::quaternion_xyzw<T>>> cache;
  auto& v = cache[n];
  if (v.empty()) v = as_xyzw(quats<T>(n));
  return v;
}

template <class F>
void finish(benchmark::State& s, std::size_t n, F&& f) {
  for (auto _ : s) {
    f();
    benchmark::ClobberMemory();
  }
  s.SetItemsProcessed(static_cast<int64_t>(s.iterations()) * static_cast<int64_t>(n));
}

/// finish() after one untimed call, for the rows that compare thread counts: every batch_mt
/// row and the one-thread N = 1e7 row beside it. At --benchmark_min_time=0.05 such a row is one
/// call per repetition, and a first 2-thread call right after one-thread rows finds the second vCPU
/// idle: on the development VM its pieces ran ~40 % slower for that one call
/// (docs/benchmarks.md, sixth pass). A workload that converts 10^7 records at a time runs
/// its calls back to back; the untimed call measures that steady state, for both rows alike.
template <class F>
void finish_warm(benchmark::State& s, std::size_t n, F&& f) {
  f();
  benchmark::ClobberMemory();
  finish(s, n, f);
}

/// Scalar-last rows (batch_xyzw) beside the batch rows, and threaded rows (batch_mt).
template <class T>
void register_layout_and_threads() {
  const std::string ty = type_name<T>();
  for (const char* code : {"ZYX", "xyz", "zxz"}) {
    const qr::euler_convention conv = qr::parse_convention(code).value();
    const std::string seq = code;
    benchmark::RegisterBenchmark(("BM_quat2euler/batch_xyzw/" + ty + "/" + seq).c_str(),
                                 [conv](benchmark::State& s) {
                                   const auto n = static_cast<std::size_t>(s.range(0));
                                   const auto& q = quats_xyzw<T>(n);
                                   std::vector<qr::euler_angles<T>> out(n);
                                   std::vector<qr::euler_status> st(n);
                                   const qr::batch::thread_limit one(1);
                                   finish(s, n, [&] {
                                     qr::batch::to_euler(std::span(q), conv, out, st);
                                     benchmark::DoNotOptimize(out.data());
                                   });
                                 })
        ->Arg(4096)
        ->Arg(1000000);
    // AVX2 forced in the same binary (the level most laptops and many servers have).
    benchmark::RegisterBenchmark(
        ("BM_quat2euler/batch_avx2/" + ty + "/" + seq).c_str(),
        [conv](benchmark::State& s) {
          const auto n = static_cast<std::size_t>(s.range(0));
          const auto& q = quats<T>(n);
          std::vector<qr::euler_angles<T>> out(n);
          std::vector<qr::euler_status> st(n);
          const qr::batch::thread_limit one(1);
          if (qr::batch::resolved_level(qr::simd_level::avx2) != qr::simd_level::avx2) {
            s.SkipWithError("no AVX2 on this CPU/build");
            return;
          }
          finish(s, n, [&] {
            qr::batch::to_euler(q, conv, out, st, {}, {}, qr::simd_level::avx2);
            benchmark::DoNotOptimize(out.data());
          });
        })
        ->Arg(4096)
        ->Arg(1000000);
    benchmark::RegisterBenchmark(("BM_euler2quat/batch_xyzw/" + ty + "/" + seq).c_str(),
                                 [conv](benchmark::State& s) {
                                   const auto n = static_cast<std::size_t>(s.range(0));
                                   const auto& e = angles<T>(n);
                                   std::vector<qr::batch::quaternion_xyzw<T>> out(n);
                                   const qr::batch::thread_limit one(1);
                                   finish(s, n, [&] {
                                     qr::batch::to_quaternion(e, conv, std::span(out));
                                     benchmark::DoNotOptimize(out.data());
                                   });
                                 })
        ->Arg(4096)
        ->Arg(1000000);
  }
  benchmark::RegisterBenchmark(("BM_quat2matrix/batch_xyzw/" + ty).c_str(),
                               [](benchmark::State& s) {
                                 const auto n = static_cast<std::size_t>(s.range(0));
                                 const auto& q = quats_xyzw<T>(n);
                                 std::vector<qr::matrix3<T>> out(n, qr::matrix3<T>::Zero());
                                 const qr::batch::thread_limit one(1);
                                 finish(s, n, [&] {
                                   qr::batch::to_matrix(std::span(q), out);
                                   benchmark::DoNotOptimize(out.data());
                                 });
                               })
      ->Arg(4096)
      ->Arg(1000000);
  benchmark::RegisterBenchmark(("BM_matrix2quat/batch_xyzw/" + ty).c_str(),
                               [](benchmark::State& s) {
                                 const auto n = static_cast<std::size_t>(s.range(0));
                                 const auto& m = matrices<T>(n);
                                 std::vector<qr::batch::quaternion_xyzw<T>> out(n);
                                 const qr::batch::thread_limit one(1);
                                 finish(s, n, [&] {
                                   qr::batch::to_quaternion(m, std::span(out));
                                   benchmark::DoNotOptimize(out.data());
                                 });
                               })
      ->Arg(4096)
      ->Arg(1000000);
  // Threads: the same call on one thread (batch) and on num_threads() (batch_mt), N = 1e7.
  const qr::euler_convention zyx = qr::parse_convention("ZYX").value();
  for (const bool mt : {false, true}) {
    benchmark::RegisterBenchmark(
        ("BM_quat2euler/" + std::string(mt ? "batch_mt/" : "batch/") + ty + "/ZYX").c_str(),
        [zyx, mt](benchmark::State& s) {
          const auto n = static_cast<std::size_t>(s.range(0));
          const auto& q = quats<T>(n);
          std::vector<qr::euler_angles<T>> out(n);
          std::vector<qr::euler_status> st(n);
          const qr::batch::thread_limit lim(mt ? qr::batch::num_threads() : 1U);
          s.counters["threads"] = qr::batch::num_threads();
          finish_warm(s, n, [&] {
            qr::batch::to_euler(q, zyx, out, st);
            benchmark::DoNotOptimize(out.data());
          });
        })
        ->Arg(10000000)
        ->UseRealTime();
  }
  benchmark::RegisterBenchmark(("BM_quat2euler/batch_mt/" + ty + "/ZYX").c_str(),
                               [zyx](benchmark::State& s) {
                                 const auto n = static_cast<std::size_t>(s.range(0));
                                 const auto& q = quats<T>(n);
                                 std::vector<qr::euler_angles<T>> out(n);
                                 std::vector<qr::euler_status> st(n);
                                 s.counters["threads"] = qr::batch::num_threads();
                                 finish_warm(s, n, [&] {
                                   qr::batch::to_euler(q, zyx, out, st);
                                   benchmark::DoNotOptimize(out.data());
                                 });
                               })
      ->Arg(1000000)
      ->UseRealTime();
  benchmark::RegisterBenchmark(("BM_quat2matrix/batch_mt/" + ty).c_str(),
                               [](benchmark::State& s) {
                                 const auto n = static_cast<std::size_t>(s.range(0));
                                 const auto& q = quats<T>(n);
                                 std::vector<qr::matrix3<T>> out(n, qr::matrix3<T>::Zero());
                                 finish_warm(s, n, [&] {
                                   qr::batch::to_matrix(q, out);
                                   benchmark::DoNotOptimize(out.data());
                                 });
                               })
      ->Arg(1000000)
      ->UseRealTime();
  benchmark::RegisterBenchmark(("BM_matrix2quat/batch_mt/" + ty).c_str(),
                               [](benchmark::State& s) {
                                 const auto n = static_cast<std::size_t>(s.range(0));
                                 const auto& m = matrices<T>(n);
                                 std::vector<qr::quaternion<T>> out(n);
                                 finish_warm(s, n, [&] {
                                   qr::batch::to_quaternion(m, out);
                                   benchmark::DoNotOptimize(out.data());
                                 });
                               })
      ->Arg(1000000)
      ->UseRealTime();
}

/// Rotating vectors: by one rotation, and vector i by quaternion i.
template <class T>
void register_rotate() {
  const std::string ty = type_name<T>();
  using V3 = qr::vector3<T>;
  auto reg = [&ty](const std::string& impl, auto body) {
    benchmark::RegisterBenchmark(("BM_rotate/" + impl + "/" + ty).c_str(), body)
        ->Arg(4096)
        ->Arg(1000000);
  };
  reg("scalar", [](benchmark::State& s) {
    const auto n = static_cast<std::size_t>(s.range(0));
    const auto& v = vectors<T>(n);
    const qr::quaternion<T> q = quats<T>(16)[3];
    std::vector<V3> out(n, V3::Zero());
    finish(s, n, [&] {
      for (std::size_t i = 0; i < n; ++i) out[i] = qr::rotate(q, v[i]);
      benchmark::DoNotOptimize(out.data());
    });
  });
  reg("eigen", [](benchmark::State& s) {
    const auto n = static_cast<std::size_t>(s.range(0));
    const auto& v = vectors<T>(n);
    const equat<T> q = qr::to_eigen(quats<T>(16)[3]);
    std::vector<V3> out(n, V3::Zero());
    finish(s, n, [&] {
      for (std::size_t i = 0; i < n; ++i) out[i] = q * v[i];
      benchmark::DoNotOptimize(out.data());
    });
  });
  reg("eigen_matrix", [](benchmark::State& s) {
    const auto n = static_cast<std::size_t>(s.range(0));
    const auto& v = vectors<T>(n);
    const equat<T> q = qr::to_eigen(quats<T>(16)[3]);
    std::vector<V3> out(n, V3::Zero());
    using Map = Eigen::Map<Eigen::Matrix<T, 3, Eigen::Dynamic>>;
    using CMap = Eigen::Map<const Eigen::Matrix<T, 3, Eigen::Dynamic>>;
    finish(s, n, [&] {
      const Eigen::Matrix<T, 3, 3> r = q.toRotationMatrix();
      Map(out.data()->data(), 3, static_cast<Eigen::Index>(n)).noalias() =
          r * CMap(v.data()->data(), 3, static_cast<Eigen::Index>(n));
      benchmark::DoNotOptimize(out.data());
    });
  });
  reg("batch", [](benchmark::State& s) {
    const auto n = static_cast<std::size_t>(s.range(0));
    const auto& v = vectors<T>(n);
    const qr::quaternion<T> q = quats<T>(16)[3];
    std::vector<V3> out(n, V3::Zero());
    const qr::batch::thread_limit one(1);
    finish(s, n, [&] {
      qr::batch::rotate(q, std::span(v), std::span(out));
      benchmark::DoNotOptimize(out.data());
    });
  });
  reg("scalar_each", [](benchmark::State& s) {
    const auto n = static_cast<std::size_t>(s.range(0));
    const auto& v = vectors<T>(n);
    const auto& q = quats<T>(n);
    std::vector<V3> out(n, V3::Zero());
    finish(s, n, [&] {
      for (std::size_t i = 0; i < n; ++i) out[i] = qr::rotate(q[i], v[i]);
      benchmark::DoNotOptimize(out.data());
    });
  });
  reg("eigen_each", [](benchmark::State& s) {
    const auto n = static_cast<std::size_t>(s.range(0));
    const auto& v = vectors<T>(n);
    const auto& q = quats<T>(n);
    std::vector<equat<T>> eq(n);
    for (std::size_t i = 0; i < n; ++i) eq[i] = qr::to_eigen(q[i]);
    std::vector<V3> out(n, V3::Zero());
    finish(s, n, [&] {
      for (std::size_t i = 0; i < n; ++i) out[i] = eq[i] * v[i];
      benchmark::DoNotOptimize(out.data());
    });
  });
  reg("batch_each", [](benchmark::State& s) {
    const auto n = static_cast<std::size_t>(s.range(0));
    const auto& v = vectors<T>(n);
    const auto& q = quats<T>(n);
    std::vector<V3> out(n, V3::Zero());
    const qr::batch::thread_limit one(1);
    finish(s, n, [&] {
      qr::batch::rotate(std::span(q), std::span(v), std::span(out));
      benchmark::DoNotOptimize(out.data());
    });
  });
  // The memory floor of the one-rotation rows (as quat2matrix/copy): the vectors moved by the
  // C library's memcpy.
  reg("copy", [](benchmark::State& s) {
    const auto n = static_cast<std::size_t>(s.range(0));
    const auto& v = vectors<T>(n);
    std::vector<V3> out(n, V3::Zero());
    finish(s, n, [&] {
      std::memcpy(out.data()->data(), v.data()->data(), n * sizeof(V3));
      benchmark::DoNotOptimize(out.data());
    });
  });
}

template <class T>
void register_type() {
  const std::string ty = type_name<T>();
  for (qr::euler_convention conv : qr::all_conventions) {
    const std::string seq = qr::to_string(conv);
    const auto ax = conv.axes();
    const int a0 = static_cast<int>(ax[0]), a1 = static_cast<int>(ax[1]),
              a2 = static_cast<int>(ax[2]);
    // quat -> Euler
    benchmark::RegisterBenchmark(("BM_quat2euler/batch/" + ty + "/" + seq).c_str(),
                                 [conv](benchmark::State& s) {
                                   const auto n = static_cast<std::size_t>(s.range(0));
                                   const auto& q = quats<T>(n);
                                   std::vector<qr::euler_angles<T>> out(n);
                                   std::vector<qr::euler_status> st(n);
                                   const qr::batch::thread_limit one(1);
                                   finish(s, n, [&] {
                                     qr::batch::to_euler(q, conv, out, st);
                                     benchmark::DoNotOptimize(out.data());
                                   });
                                 })
        ->Arg(4096)
        ->Arg(1000000);
    benchmark::RegisterBenchmark(("BM_quat2euler/scalar/" + ty + "/" + seq).c_str(),
                                 [conv](benchmark::State& s) {
                                   const auto n = static_cast<std::size_t>(s.range(0));
                                   const auto& q = quats<T>(n);
                                   std::vector<qr::euler_angles<T>> out(n);
                                   std::vector<qr::euler_status> st(n);
                                   finish(s, n, [&] {
                                     for (std::size_t i = 0; i < n; ++i) {
                                       const auto r = qr::to_euler(q[i], conv);
                                       out[i] = r.angles;
                                       st[i] = r.status;
                                     }
                                     benchmark::DoNotOptimize(out.data());
                                   });
                                 })
        ->Arg(4096)
        ->Arg(1000000);
    const auto ex = qr::detail::extrinsic_axes(conv);
    benchmark::RegisterBenchmark(("BM_quat2euler/fastmath/" + ty + "/" + seq).c_str(),
                                 [conv, ex](benchmark::State& s) {
                                   const auto n = static_cast<std::size_t>(s.range(0));
                                   const auto& q = quats<T>(n);
                                   std::vector<qr::euler_angles<T>> out(n);
                                   finish(s, n, [&] {
                                     quatregion_bench::fastmath_quat2euler(
                                         &q.data()->w, n, ex[0], ex[1], ex[2], conv.intrinsic(),
                                         &out.data()->first);
                                     benchmark::DoNotOptimize(out.data());
                                   });
                                 })
        ->Arg(4096)
        ->Arg(1000000);
    if (conv.intrinsic()) {
      benchmark::RegisterBenchmark(
          ("BM_quat2euler/eigen/" + ty + "/" + seq).c_str(),
          [a0, a1, a2](benchmark::State& s) {
            const auto n = static_cast<std::size_t>(s.range(0));
            const auto& q = quats<T>(n);
            std::vector<Eigen::Matrix<T, 3, 1>> out(n, Eigen::Matrix<T, 3, 1>::Zero());
            finish(s, n, [&] {
              for (std::size_t i = 0; i < n; ++i) {
                out[i] = qr::to_eigen(q[i]).toRotationMatrix().eulerAngles(a0, a1, a2);
              }
              benchmark::DoNotOptimize(out.data());
            });
          })
          ->Arg(4096)
          ->Arg(1000000);
      benchmark::RegisterBenchmark(("BM_euler2quat/eigen/" + ty + "/" + seq).c_str(),
                                   [a0, a1, a2](benchmark::State& s) {
                                     const auto n = static_cast<std::size_t>(s.range(0));
                                     const auto& e = angles<T>(n);
                                     std::vector<equat<T>> out(n);
                                     finish(s, n, [&] {
                                       for (std::size_t i = 0; i < n; ++i) {
                                         out[i] = Eigen::AngleAxis<T>(e[i].first, unit<T>(a0)) *
                                                  Eigen::AngleAxis<T>(e[i].second, unit<T>(a1)) *
                                                  Eigen::AngleAxis<T>(e[i].third, unit<T>(a2));
                                       }
                                       benchmark::DoNotOptimize(out.data());
                                     });
                                   })
          ->Arg(4096)
          ->Arg(1000000);
    }
    // Euler -> quat
    benchmark::RegisterBenchmark(("BM_euler2quat/batch/" + ty + "/" + seq).c_str(),
                                 [conv](benchmark::State& s) {
                                   const auto n = static_cast<std::size_t>(s.range(0));
                                   const auto& e = angles<T>(n);
                                   std::vector<qr::quaternion<T>> out(n);
                                   const qr::batch::thread_limit one(1);
                                   finish(s, n, [&] {
                                     qr::batch::to_quaternion(e, conv, out);
                                     benchmark::DoNotOptimize(out.data());
                                   });
                                 })
        ->Arg(4096)
        ->Arg(1000000);
    benchmark::RegisterBenchmark(("BM_euler2quat/scalar/" + ty + "/" + seq).c_str(),
                                 [conv](benchmark::State& s) {
                                   const auto n = static_cast<std::size_t>(s.range(0));
                                   const auto& e = angles<T>(n);
                                   std::vector<qr::quaternion<T>> out(n);
                                   finish(s, n, [&] {
                                     for (std::size_t i = 0; i < n; ++i) {
                                       out[i] = qr::to_quaternion(e[i], conv);
                                     }
                                     benchmark::DoNotOptimize(out.data());
                                   });
                                 })
        ->Arg(4096)
        ->Arg(1000000);
  }
  // quat <-> matrix (no sequence)
  benchmark::RegisterBenchmark(("BM_quat2matrix/batch/" + ty).c_str(),
                               [](benchmark::State& s) {
                                 const auto n = static_cast<std::size_t>(s.range(0));
                                 const auto& q = quats<T>(n);
                                 std::vector<qr::matrix3<T>> out(n, qr::matrix3<T>::Zero());
                                 const qr::batch::thread_limit one(1);
                                 finish(s, n, [&] {
                                   qr::batch::to_matrix(q, out);
                                   benchmark::DoNotOptimize(out.data());
                                 });
                               })
      ->Arg(4096)
      ->Arg(1000000);
  benchmark::RegisterBenchmark(("BM_quat2matrix/scalar/" + ty).c_str(),
                               [](benchmark::State& s) {
                                 const auto n = static_cast<std::size_t>(s.range(0));
                                 const auto& q = quats<T>(n);
                                 std::vector<qr::matrix3<T>> out(n, qr::matrix3<T>::Zero());
                                 finish(s, n, [&] {
                                   for (std::size_t i = 0; i < n; ++i) out[i] = qr::to_matrix(q[i]);
                                   benchmark::DoNotOptimize(out.data());
                                 });
                               })
      ->Arg(4096)
      ->Arg(1000000);
  benchmark::RegisterBenchmark(("BM_quat2matrix/eigen/" + ty).c_str(),
                               [](benchmark::State& s) {
                                 const auto n = static_cast<std::size_t>(s.range(0));
                                 const auto& q = quats<T>(n);
                                 std::vector<qr::matrix3<T>> out(n, qr::matrix3<T>::Zero());
                                 finish(s, n, [&] {
                                   for (std::size_t i = 0; i < n; ++i)
                                     out[i] = qr::to_eigen(q[i]).toRotationMatrix();
                                   benchmark::DoNotOptimize(out.data());
                                 });
                               })
      ->Arg(4096)
      ->Arg(1000000);
  benchmark::RegisterBenchmark(("BM_matrix2quat/batch/" + ty).c_str(),
                               [](benchmark::State& s) {
                                 const auto n = static_cast<std::size_t>(s.range(0));
                                 const auto& m = matrices<T>(n);
                                 std::vector<qr::quaternion<T>> out(n);
                                 const qr::batch::thread_limit one(1);
                                 finish(s, n, [&] {
                                   qr::batch::to_quaternion(m, out);
                                   benchmark::DoNotOptimize(out.data());
                                 });
                               })
      ->Arg(4096)
      ->Arg(1000000);
  benchmark::RegisterBenchmark(("BM_matrix2quat/scalar/" + ty).c_str(),
                               [](benchmark::State& s) {
                                 const auto n = static_cast<std::size_t>(s.range(0));
                                 const auto& m = matrices<T>(n);
                                 std::vector<qr::quaternion<T>> out(n);
                                 finish(s, n, [&] {
                                   for (std::size_t i = 0; i < n; ++i)
                                     out[i] = qr::to_quaternion(m[i]);
                                   benchmark::DoNotOptimize(out.data());
                                 });
                               })
      ->Arg(4096)
      ->Arg(1000000);
  benchmark::RegisterBenchmark(("BM_matrix2quat/eigen/" + ty).c_str(),
                               [](benchmark::State& s) {
                                 const auto n = static_cast<std::size_t>(s.range(0));
                                 const auto& m = matrices<T>(n);
                                 std::vector<equat<T>> out(n);
                                 finish(s, n, [&] {
                                   for (std::size_t i = 0; i < n; ++i) out[i] = equat<T>(m[i]);
                                   benchmark::DoNotOptimize(out.data());
                                 });
                               })
      ->Arg(4096)
      ->Arg(1000000);
  // The memory floor of the matrix rows: the same records read and written, no arithmetic
  // (a 4-scalar record copied into the 9 scalars of a matrix, and back), so that
  // copy/batch says how close the batch call gets to moving its bytes.
  benchmark::RegisterBenchmark(("BM_quat2matrix/copy/" + ty).c_str(),
                               [](benchmark::State& s) {
                                 const auto n = static_cast<std::size_t>(s.range(0));
                                 const auto& q = quats<T>(n);
                                 std::vector<qr::matrix3<T>> out(n, qr::matrix3<T>::Zero());
                                 finish(s, n, [&] {
                                   for (std::size_t i = 0; i < n; ++i) {
                                     // two 4-scalar moves and one scalar, as the kernels
                                     // store (a scalar loop is vectorised worse by GCC)
                                     T* d = out[i].data();
                                     std::memcpy(d, &q[i], 4 * sizeof(T));
                                     std::memcpy(d + 4, &q[i], 4 * sizeof(T));
                                     d[8] = q[i].w;
                                   }
                                   benchmark::DoNotOptimize(out.data());
                                 });
                               })
      ->Arg(4096)
      ->Arg(1000000);
  benchmark::RegisterBenchmark(("BM_matrix2quat/copy/" + ty).c_str(),
                               [](benchmark::State& s) {
                                 const auto n = static_cast<std::size_t>(s.range(0));
                                 const auto& m = matrices<T>(n);
                                 std::vector<qr::quaternion<T>> out(n);
                                 finish(s, n, [&] {
                                   for (std::size_t i = 0; i < n; ++i) {
                                     const T* a = m[i].data();
                                     // every scalar of the record is read
                                     out[i] = qr::quaternion<T>::wxyz(
                                         a[0] + a[4], a[1] + a[5], a[2] + a[6], a[3] + a[7] + a[8]);
                                   }
                                   benchmark::DoNotOptimize(out.data());
                                 });
                               })
      ->Arg(4096)
      ->Arg(1000000);
  register_layout_and_threads<T>();
  register_rotate<T>();
}

const bool registered = [] {
  register_type<double>();
  register_type<float>();
  return true;
}();

}  // namespace
