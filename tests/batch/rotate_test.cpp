// batch::rotate (one rotation for many vectors, and vector i by quaternion i) against the
// scalar rotate(q, v) at every SIMD level, every length through block and tail paths,
// non-unit quaternions and in-place use.
#include <algorithm>
#include <cmath>
#include <limits>
#include <quatregion/batch.hpp>
#include <vector>

#include "support/catch.hpp"
#include "support/random.hpp"

using namespace quatregion;

namespace {

constexpr simd_level all_levels[] = {simd_level::automatic, simd_level::scalar, simd_level::sse2,
                                     simd_level::avx2, simd_level::avx512};

template <class T>
T bound(const vector3<T>& v) {
  return T(8) * std::numeric_limits<T>::epsilon() * (T(1) + v.norm());
}

}  // namespace

TEMPLATE_TEST_CASE("scalar rotate agrees with the matrix route and Eigen", "[batch][rotate]", float,
                   double) {
  using T = TestType;
  auto g = test::make_engine(61);
  for (int i = 0; i < 200; ++i) {
    const quaternion<T> q = T(i % 3 + 1) * test::random_unit_quaternion<T>(g);
    const vector3<T> v(T(i % 5) - T(2), T(0.25) * T(i % 7), T(-1.5));
    const vector3<T> r = rotate(q, v);
    CHECK((r - rotate_via_matrix(q, v)).cwiseAbs().maxCoeff() <= bound(v));
    CHECK((r - to_eigen(normalized(q)) * v).cwiseAbs().maxCoeff() <= bound(v));
    CHECK(std::fabs(r.norm() - v.norm()) <= bound(v));
  }
}

TEMPLATE_TEST_CASE("batch rotate equals the scalar rotate", "[batch][rotate]", float, double) {
  using T = TestType;
  auto g = test::make_engine(62);
  for (simd_level level : all_levels) {
    for (std::size_t n = 0; n <= 67; n += (n < 35 ? 1 : 4)) {
      INFO("n " << n << " level " << batch::to_string(level));
      std::vector<quaternion<T>> q(n);
      std::vector<vector3<T>> v(n);
      for (std::size_t i = 0; i < n; ++i) {
        q[i] = (i % 4 == 0 ? T(2.5) : T(1)) * test::random_unit_quaternion<T>(g);
        v[i] = vector3<T>(T(i) - T(20), T(0.5) * T(i % 5), T(1) / T(i + 1));
      }
      const quaternion<T> one = T(0.7) * test::random_unit_quaternion<T>(g);
      std::vector<vector3<T>> a(n), b(n);
      REQUIRE(batch::rotate(one, std::span<const vector3<T>>(v), std::span(a), level) == n);
      REQUIRE(batch::rotate(std::span<const quaternion<T>>(q), std::span<const vector3<T>>(v),
                            std::span(b), level) == n);
      for (std::size_t i = 0; i < n; ++i) {
        INFO("element " << i);
        CHECK((a[i] - rotate(one, v[i])).cwiseAbs().maxCoeff() <= bound(v[i]));
        CHECK((b[i] - rotate(q[i], v[i])).cwiseAbs().maxCoeff() <= bound(v[i]));
      }
      // In place: out may be the input.
      std::vector<vector3<T>> w = v;
      batch::rotate(std::span<const quaternion<T>>(q), std::span<const vector3<T>>(w), std::span(w),
                    level);
      CHECK(w == b);
      // One record off the allocations' starts (the 3-scalar records' loads and stores by
      // 128-bit halves then straddle other boundaries), a sentinel record on each side of the
      // outputs: the same bits, and nothing written outside the n records.
      const vector3<T> sentinel(T(7), T(7), T(7));
      std::vector<vector3<T>> vs(n + 1);
      std::copy(v.begin(), v.end(), vs.begin() + 1);
      std::vector<vector3<T>> as(n + 2, sentinel), bs(n + 2, sentinel);
      const auto vin = std::span<const vector3<T>>(vs).subspan(1, n);
      REQUIRE(batch::rotate(one, vin, std::span(as).subspan(1, n), level) == n);
      REQUIRE(batch::rotate(std::span<const quaternion<T>>(q), vin, std::span(bs).subspan(1, n),
                            level) == n);
      CHECK(as.front() == sentinel);
      CHECK(as.back() == sentinel);
      CHECK(bs.front() == sentinel);
      CHECK(bs.back() == sentinel);
      CHECK(std::equal(a.begin(), a.end(), as.begin() + 1));
      CHECK(std::equal(b.begin(), b.end(), bs.begin() + 1));
    }
  }
}

TEMPLATE_TEST_CASE("batch rotate: out-of-range elements take the scalar path, in place or not",
                   "[batch][rotate]", float, double) {
  // Elements outside the kernel's range (huge or tiny q, huge or tiny non-zero v, NaN) get the
  // scalar rotate; every other element the kernel. Each element's result is the same out of
  // place and in place, and whatever the neighbours.
  using T = TestType;
  auto g = test::make_engine(63);
  const T huge = sizeof(T) == 8 ? T(1e200) : T(1e30);
  const T tiny = sizeof(T) == 8 ? T(1e-200) : T(1e-30);
  for (simd_level level : all_levels) {
    const std::size_t n = 131;
    std::vector<quaternion<T>> q(n);
    std::vector<vector3<T>> v(n);
    for (std::size_t i = 0; i < n; ++i) {
      q[i] = test::random_unit_quaternion<T>(g);
      v[i] = vector3<T>(T(i) - T(60), T(0.25) * T(i % 7), T(2));
    }
    q[3] = huge * q[3];
    q[40] = tiny * q[40];
    v[41] = vector3<T>(huge, -huge, T(0));
    v[77] = vector3<T>(tiny, T(0), tiny);
    v[100] = vector3<T>(std::numeric_limits<T>::quiet_NaN(), T(1), T(0));
    std::vector<vector3<T>> out(n);
    INFO("level " << batch::to_string(level));
    REQUIRE(batch::rotate(std::span<const quaternion<T>>(q), std::span<const vector3<T>>(v),
                          std::span(out), level) == n);
    for (std::size_t i : {std::size_t(3), std::size_t(40), std::size_t(41), std::size_t(77)}) {
      INFO("element " << i);
      const vector3<T> s = rotate(q[i], v[i]);
      CHECK((out[i] - s).cwiseAbs().maxCoeff() <= bound(s));
    }
    CHECK(out[100].hasNaN());
    for (std::size_t i = 0; i < n; ++i) {
      if (i != 3 && i != 40 && i != 41 && i != 77 && i != 100) {
        INFO("element " << i);
        CHECK((out[i] - rotate(q[i], v[i])).cwiseAbs().maxCoeff() <= bound(v[i]));
      }
    }
    std::vector<vector3<T>> w = v;
    batch::rotate(std::span<const quaternion<T>>(q), std::span<const vector3<T>>(w), std::span(w),
                  level);
    for (std::size_t i = 0; i < n; ++i) {
      INFO("element " << i);
      CHECK((w[i] == out[i] || (w[i].hasNaN() && out[i].hasNaN())));
    }
  }
}

TEMPLATE_TEST_CASE("batch rotate: a span whose only out-of-range element is of one kind",
                   "[batch][rotate]", float, double) {
  // The kernel reports whether a span holds an element outside its range, and only then does
  // the driver redo such elements. Above, several kinds share one span, so a check the
  // kernel missed could hide behind another's report. Here one element of an everyday span
  // is out of range in one way only, at every position of a register, in and out of place;
  // a vector whose |v|^2 underflows to 0 is not zero (subnormal: the kernel's products would
  // lose their precision).
  using T = TestType;
  using L = std::numeric_limits<T>;
  auto g = test::make_engine(64);
  const T huge = sizeof(T) == 8 ? T(1e160) : T(1e20F);
  const T tiny = sizeof(T) == 8 ? T(1e-170) : T(1e-25F);
  const T sub = std::numeric_limits<T>::denorm_min();
  for (int kind = 0; kind < 6; ++kind) {
    for (std::size_t at = 0; at < 20; ++at) {
      std::vector<quaternion<T>> q(41);
      std::vector<vector3<T>> v(41);
      for (std::size_t i = 0; i < q.size(); ++i) {
        q[i] = test::random_unit_quaternion<T>(g);
        v[i] = vector3<T>(T(i % 9) - T(4), T(0.5), T(1) / T(i + 1));
      }
      switch (kind) {
        case 0:  // |q|^2 above the range
          q[at] = huge * q[at];
          break;
        case 1:  // below it
          q[at] = tiny * q[at];
          break;
        case 2:  // |v|^2 above it
          v[at] = vector3<T>(huge, T(0), -huge);
          break;
        case 3:  // below it (not zero)
          v[at] = vector3<T>(tiny, tiny, T(0));
          break;
        case 4:  // |q|^2 overflows
          q[at].x = L::max();
          break;
        default:  // a subnormal v (its |v|^2 underflows to 0)
          v[at] = vector3<T>(T(3e5) * sub, -T(1e5) * sub, sub);
          break;
      }
      for (simd_level level : all_levels) {
        INFO("kind " << kind << " at " << at << " level " << batch::to_string(level));
        std::vector<vector3<T>> out(q.size());
        REQUIRE(batch::rotate(std::span<const quaternion<T>>(q), std::span<const vector3<T>>(v),
                              std::span(out), level) == q.size());
        std::vector<vector3<T>> w = v;
        batch::rotate(std::span<const quaternion<T>>(q), std::span<const vector3<T>>(w),
                      std::span(w), level);
        for (std::size_t i = 0; i < q.size(); ++i) {
          INFO("element " << i);
          const vector3<T> s = rotate(q[i], v[i]);
          REQUIRE(s.allFinite());
          CHECK((out[i] - s).cwiseAbs().maxCoeff() <= bound(s));
          // relative too: the tiny and subnormal vectors' results keep their precision
          CHECK((out[i] - s).norm() <= T(8) * L::epsilon() * s.norm());
          CHECK(w[i] == out[i]);
        }
      }
    }
  }
}

TEMPLATE_TEST_CASE("batch rotate: spans of several MiB (non-temporal stores, alignment prologue)",
                   "[batch][rotate]", float, double) {
  // Outputs of >= 4 MiB take the streaming path on AVX-512: start them at several
  // alignments so that the prologue length varies, and once in place. Every element is
  // compared with the same call over short pieces (ordinary stores), which must give the
  // same bits, and a sample with the scalar rotate.
  using T = TestType;
  const std::size_t n = (std::size_t(4) << 20) / (3 * sizeof(T)) + 29;
  auto g = test::make_engine(63);
  std::vector<quaternion<T>> q(n);
  std::vector<vector3<T>> v(n);
  for (std::size_t i = 0; i < n; ++i) {
    q[i] = (i % 3 == 0 ? T(2) : T(1)) * test::random_unit_quaternion<T>(g);
    v[i] = vector3<T>(T(i % 17) - T(8), T(0.25) * T(i % 5), T(1) / T(i % 11 + 1));
  }
  q[n / 2] = T(1e-30) * q[n / 2];  // out of the kernel's range: the scalar path mid-span
  const quaternion<T> one = T(0.5) * test::random_unit_quaternion<T>(g);
  const std::size_t piece = 1000;  // 12-24 kB outputs: ordinary stores
  std::vector<vector3<T>> ref_one(n), ref_each(n);
  for (std::size_t b = 0; b < n; b += piece) {
    const std::size_t len = std::min(piece, n - b);
    batch::rotate(one, std::span<const vector3<T>>(v).subspan(b, len),
                  std::span(ref_one).subspan(b, len));
    batch::rotate(std::span<const quaternion<T>>(q).subspan(b, len),
                  std::span<const vector3<T>>(v).subspan(b, len),
                  std::span(ref_each).subspan(b, len));
  }
  for (std::size_t i = 0; i < n; i += 97) {
    CHECK((ref_one[i] - rotate(one, v[i])).cwiseAbs().maxCoeff() <= bound(v[i]));
    CHECK((ref_each[i] - rotate(q[i], v[i])).cwiseAbs().maxCoeff() <= bound(v[i]));
  }
  for (std::size_t shift : {0UL, 1UL, 2UL, 5UL}) {
    INFO("shift " << shift);
    std::vector<vector3<T>> a(n + shift), b(n + shift);
    batch::rotate(one, std::span<const vector3<T>>(v), std::span(a).subspan(shift, n));
    batch::rotate(std::span<const quaternion<T>>(q), std::span<const vector3<T>>(v),
                  std::span(b).subspan(shift, n));
    std::size_t bad = 0;
    for (std::size_t i = 0; i < n; ++i) {
      bad += (a[shift + i] == ref_one[i] && b[shift + i] == ref_each[i]) ? 0U : 1U;
    }
    CHECK(bad == 0);
  }
  std::vector<vector3<T>> w = v;
  batch::rotate(std::span<const quaternion<T>>(q), std::span<const vector3<T>>(w), std::span(w));
  CHECK(w == ref_each);
}
