// Every batch conversion at each SIMD level this CPU runs, forced in the same binary
// (docs/benchmarks.md, round 2, seventh pass: whether AVX2 is the right level on a CPU that
// splits 256-bit operations in two, such as AMD Zen 1).
//   simd_levels [N ...]   (default 4096 1000000)
// One line per type, N and level: ns per element (median of 15 timings of 20 calls, one
// thread) for quat -> Euler (ZYX), Euler -> quat, quat -> matrix, matrix -> quat, rotate by one
// rotation and rotate vector i by quaternion i.
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <quatregion/batch.hpp>
#include <random>
#include <span>
#include <string>
#include <vector>

using namespace quatregion;

namespace {

template <class F>
double ns_per_element(std::size_t n, F&& f) {
  std::vector<double> t;
  for (int r = 0; r < 15; ++r) {
    const auto a = std::chrono::steady_clock::now();
    for (int k = 0; k < 20; ++k) {
      f();
    }
    const auto b = std::chrono::steady_clock::now();
    t.push_back(std::chrono::duration<double, std::nano>(b - a).count() / 20.0 /
                static_cast<double>(n));
  }
  std::sort(t.begin(), t.end());
  return t[t.size() / 2];
}

template <class T>
void run(const char* type, std::size_t n) {
  std::mt19937_64 g(1);
  std::normal_distribution<double> d;
  std::vector<quaternion<T>> q(n);
  for (auto& x : q) {
    x = normalized(quaternion<double>::wxyz(d(g), d(g), d(g), d(g))).template cast<T>();
  }
  std::vector<vector3<T>> v(n, vector3<T>::Zero()), vo(n, vector3<T>::Zero());
  for (auto& x : v) {
    x = vector3<T>(static_cast<T>(d(g)), static_cast<T>(d(g)), static_cast<T>(d(g)));
  }
  std::vector<matrix3<T>> m(n, matrix3<T>::Zero());
  for (std::size_t i = 0; i < n; ++i) {
    m[i] = to_matrix(q[i]);
  }
  std::vector<euler_angles<T>> e(n);
  std::vector<euler_status> st(n);
  std::vector<quaternion<T>> qo(n);
  const euler_convention conv = parse_convention("ZYX").value();
  const std::span<const quaternion<T>> cq(q);
  const std::span<const vector3<T>> cv(v);
  const batch::thread_limit one(1);
  for (const simd_level lv :
       {simd_level::scalar, simd_level::sse2, simd_level::avx2, simd_level::avx512}) {
    if (lv != simd_level::scalar && batch::resolved_level(lv) != lv) {
      continue;  // not on this CPU or in this build
    }
    const double q2e = ns_per_element(n, [&] { batch::to_euler(cq, conv, e, st, {}, {}, lv); });
    const double e2q = ns_per_element(
        n, [&] { batch::to_quaternion(std::span<const euler_angles<T>>(e), conv, qo, lv); });
    const double q2m = ns_per_element(n, [&] { batch::to_matrix(cq, m, lv); });
    const double m2q = ns_per_element(
        n, [&] { batch::to_quaternion(std::span<const matrix3<T>>(m), std::span(qo), lv); });
    const double rot1 = ns_per_element(n, [&] { batch::rotate(q[3], cv, vo, lv); });
    const double rot_each = ns_per_element(n, [&] { batch::rotate(cq, cv, vo, lv); });
    std::printf(
        "%s N=%-8zu %-7s quat->euler %7.2f  euler->quat %7.2f  quat->matrix %6.2f  "
        "matrix->quat %6.2f  rotate one %6.2f  rotate each %6.2f\n",
        type, n, std::string(batch::to_string(lv)).c_str(), q2e, e2q, q2m, m2q, rot1, rot_each);
  }
}

}  // namespace

int main(int argc, char** argv) {
  std::vector<std::size_t> sizes;
  for (int i = 1; i < argc; ++i) {
    const long long k = std::atoll(argv[i]);
    if (k <= 0) {
      std::fprintf(stderr, "simd_levels: N must be a positive integer, not \"%s\"\n", argv[i]);
      return 2;
    }
    sizes.push_back(static_cast<std::size_t>(k));
  }
  if (sizes.empty()) {
    sizes = {4096, 1000000};
  }
  for (const std::size_t n : sizes) {
    run<float>("f32", n);
    run<double>("f64", n);
  }
  return 0;
}
