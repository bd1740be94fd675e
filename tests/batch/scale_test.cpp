// "Any non-zero scale" and huge angles in the batch path (issue 11, items 1 and 6), at every
// dispatch level: extreme-magnitude quaternions (5e-324 .. 1.7e308 components, mixed scales)
// interleaved with everyday ones, so SIMD blocks mix normal and rescaled lanes; batch and
// scalar agree on status and value.
#include <cmath>
#include <limits>
#include <quatregion/batch.hpp>
#include <vector>

#include "support/catch.hpp"
#include "support/random.hpp"

using namespace quatregion;

namespace {

constexpr simd_level levels[] = {simd_level::automatic, simd_level::scalar, simd_level::sse2,
                                 simd_level::avx2, simd_level::avx512};

template <class T>
std::vector<T> scales() {
  using L = std::numeric_limits<T>;
  if constexpr (sizeof(T) == 8) {
    return {L::denorm_min(), T(1e-310), T(1e-170), T(1e-60), T(1e60), T(1e200), T(1.7e308) / T(2)};
  } else {
    return {L::denorm_min(), T(1e-40F), T(1e-25F), T(1e-6F), T(1e6F), T(1e25F), T(3.4e38F) / T(2)};
  }
}

/// Everyday and extreme quaternions, interleaved (odd length, so every level has a tail).
template <class T>
std::vector<quaternion<T>> inputs() {
  using Q = quaternion<T>;
  auto g = test::make_engine(111);
  std::vector<Q> v;
  const T big = std::numeric_limits<T>::max();
  const T tiny = std::numeric_limits<T>::denorm_min();
  for (T s : scales<T>()) {
    for (int i = 0; i < 9; ++i) {
      const Q u = test::random_unit_quaternion<T>(g);
      v.push_back(u);
      const Q q = Q::wxyz(s * u.w, s * u.x, s * u.y, s * u.z);
      if (squared_norm(q.template cast<long double>()) > 0) {
        v.push_back(q);
      }
    }
    v.push_back(Q::wxyz(0, s, 0, 0));
    v.push_back(Q::wxyz(s, 0, 0, s));
    v.push_back(Q::wxyz(s, s, s, s));
  }
  v.push_back(Q::wxyz(big, 0, 0, big));
  v.push_back(Q::wxyz(big, tiny, 0, 0));
  v.push_back(Q::wxyz(1, tiny, 0, 0));
  v.push_back(Q::wxyz(0, 0, 0, 0));  // invalid: the status must say so at every level
  v.push_back(Q::wxyz(std::numeric_limits<T>::quiet_NaN(), 1, 0, 0));
  v.push_back(Q::wxyz(1, std::numeric_limits<T>::infinity(), 0, 0));
  if (v.size() % 2 == 0) {
    v.push_back(Q::wxyz(1, 2, 3, 4));
  }
  return v;
}

template <class T>
constexpr T bound() {
  return sizeof(T) == 8 ? T(1e-14) : T(4e-6F);
}

}  // namespace

TEMPLATE_TEST_CASE("batch to_euler and to_matrix at every scale and level", "[batch][scaling]",
                   float, double) {
  using T = TestType;
  const std::vector<quaternion<T>> q = inputs<T>();
  const std::size_t n = q.size();
  for (const auto& pc : {parse_convention("ZYX"), parse_convention("xyz"), parse_convention("ZXZ"),
                         parse_convention("yxy")}) {
    const euler_convention conv = pc.value();
    for (simd_level level : levels) {
      std::vector<euler_angles<T>> out(n);
      std::vector<euler_status> st(n);
      std::vector<T> dist(n);
      REQUIRE(batch::to_euler(q, conv, out, st, dist, {}, level) == n);
      std::vector<matrix3<T>> m(n);
      REQUIRE(batch::to_matrix(q, m, level) == n);
      for (std::size_t i = 0; i < n; ++i) {
        INFO(to_string(conv) << " level " << batch::to_string(level) << " i " << i << " q = ("
                             << q[i].w << ", " << q[i].x << ", " << q[i].y << ", " << q[i].z
                             << ")");
        const euler_result<T> ref = to_euler(q[i], conv);
        REQUIRE(st[i] == ref.status);
        if (!ref.ok()) {
          CHECK(out[i] == euler_angles<T>{});
          CHECK(std::isnan(dist[i]));
          continue;
        }
        REQUIRE(std::isfinite(out[i].first));
        REQUIRE(std::isfinite(out[i].second));
        REQUIRE(std::isfinite(out[i].third));
        REQUIRE(std::isfinite(dist[i]));
        CHECK(rotation_distance(to_quaternion(out[i], conv), q[i]) <= bound<T>());
        // A finite non-zero q has a finite rotation matrix at every level, equal to the scalar one.
        REQUIRE(m[i].allFinite());
        CHECK((m[i] - to_matrix(q[i])).cwiseAbs().maxCoeff() <= bound<T>());
      }
    }
  }
}

TEMPLATE_TEST_CASE(
    "batch to_matrix and to_euler: a span whose only out-of-range element is of one kind",
    "[batch][scaling]", float, double) {
  // The kernels report whether a piece holds an element they cannot scale, and only then does
  // the driver redo such elements; in the mixed spans above a tiny element could report a
  // piece whose huge ones a kernel had missed. Here each span holds everyday quaternions and
  // one abnormal element of one kind only (too small, too large, not finite), at every
  // position of a register.
  using T = TestType;
  using Q = quaternion<T>;
  using L = std::numeric_limits<T>;
  auto g = test::make_engine(112);
  const T kinds[] = {L::denorm_min(),
                     sizeof(T) == 8 ? T(1e-170) : T(1e-25F),
                     sizeof(T) == 8 ? T(1e160) : T(1e20F),
                     L::max() / T(2),
                     L::infinity(),
                     L::quiet_NaN()};
  const euler_convention conv = parse_convention("ZYX").value();
  for (const T s : kinds) {
    for (std::size_t at = 0; at < 20; ++at) {
      std::vector<Q> q;
      for (std::size_t i = 0; i < 41; ++i) {
        q.push_back(test::random_unit_quaternion<T>(g));
      }
      const Q u = q[at];
      q[at] = Q::wxyz(s * u.w, s * u.x, s * u.y, s * u.z);
      for (simd_level level : levels) {
        std::vector<matrix3<T>> m(q.size());
        REQUIRE(batch::to_matrix(q, m, level) == q.size());
        std::vector<euler_angles<T>> e(q.size());
        std::vector<euler_status> st(q.size());
        REQUIRE(batch::to_euler(q, conv, e, st, {}, {}, level) == q.size());
        INFO("scale " << s << " at " << at << " level " << batch::to_string(level));
        if (std::isfinite(s)) {
          REQUIRE(m[at].allFinite());
        }
        for (std::size_t i = 0; i < q.size(); ++i) {
          INFO("element " << i);
          const matrix3<T> ref = to_matrix(q[i]);
          if (ref.allFinite()) {
            CHECK((m[i] - ref).cwiseAbs().maxCoeff() <= bound<T>());
          } else {
            CHECK(!m[i].allFinite());  // not finite in, not finite out, as the scalar path
          }
          const euler_result<T> er = to_euler(q[i], conv);
          REQUIRE(st[i] == er.status);
          if (er.ok()) {
            CHECK(rotation_distance(to_quaternion(e[i], conv), q[i]) <= bound<T>());
          } else {
            CHECK(e[i] == euler_angles<T>{});
          }
        }
      }
    }
  }
}

TEMPLATE_TEST_CASE("batch Euler -> quaternion and convert reduce huge angles as the scalar path",
                   "[batch][scaling]", float, double) {
  using T = TestType;
  auto g = test::make_engine(6);
  std::uniform_real_distribution<double> mant(1.0, 2.0);
  std::vector<euler_angles<T>> e;
  const int max_exp = std::numeric_limits<T>::max_exponent - 1;
  for (int i = 0; i < 101; ++i) {
    const auto a = [&](int k) { return static_cast<T>(std::ldexp(mant(g), k % max_exp)); };
    e.push_back({a(10 + 7 * i), T(i % 2 == 0 ? -1 : 1) * a(20 + 3 * i), a(5 * i)});
    e.push_back({T(0.1F) * T(i), T(-0.2F), T(0.3F)});
  }
  e.push_back({std::numeric_limits<T>::max(), -std::numeric_limits<T>::max(), T(1e30F)});
  const std::size_t n = e.size();
  const euler_convention from = parse_convention("ZYX").value();
  const euler_convention to = parse_convention("zxz").value();
  for (simd_level level : levels) {
    std::vector<quaternion<T>> q(n);
    REQUIRE(batch::to_quaternion(e, from, q, level) == n);
    std::vector<euler_angles<T>> c(n);
    std::vector<euler_status> st(n);
    REQUIRE(batch::convert(e, from, to, c, st, {}, {}, level) == n);
    for (std::size_t i = 0; i < n; ++i) {
      INFO("level " << batch::to_string(level) << " i " << i << " angles " << e[i].first << " "
                    << e[i].second << " " << e[i].third);
      const quaternion<T> ref = to_quaternion(e[i], from);
      REQUIRE(is_finite(q[i]));
      CHECK(rotation_distance(q[i], ref) <= bound<T>());
      const euler_result<T> cr = convert(e[i], from, to);
      CHECK(st[i] == cr.status);
      CHECK(rotation_distance(to_quaternion(c[i], to), ref) <= T(4) * bound<T>());
    }
  }
}
