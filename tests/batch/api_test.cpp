// Batch conversions (batch.hpp) against the scalar path, at every SIMD level the CPU and the
// build support: the same status for every element (except where the scalar distance lies
// within 8 eps of a threshold: the batch's own distance decides there), angles and rotations
// within the bounds.
#include <quatregion/batch.hpp>
#if __has_include(<xsimd/xsimd.hpp>)
#include <quatregion/batch/kernels.hpp>
#define QUATREGION_TEST_KERNELS 1
#endif

#include <bit>
#include <cmath>
#include <cstring>
#include <limits>
#include <numbers>
#include <vector>

#include "support/approx.hpp"
#include "support/catch.hpp"
#include "support/random.hpp"
#include "support/reference.hpp"

using namespace quatregion;

namespace {

constexpr simd_level all_levels[] = {simd_level::scalar, simd_level::sse2, simd_level::avx2,
                                     simd_level::avx512};

template <class T>
constexpr T angle_bound() {
  return sizeof(T) == 8 ? T(4e-15) : T(4e-6);
}
template <class T>
constexpr T rotation_bound() {
  return sizeof(T) == 8 ? T(1e-14) : T(2e-6);
}

/// The hard cases of the brief, plus random ones, for one convention.
template <class T>
std::vector<quaternion<T>> hard_inputs(euler_convention conv, std::mt19937_64& g) {
  using Q = quaternion<T>;
  std::vector<Q> v;
  const T inf = std::numeric_limits<T>::infinity();
  const T nan = std::numeric_limits<T>::quiet_NaN();
  v.push_back(Q::identity());
  v.push_back(Q::wxyz(T(-1), T(0), T(0), T(0)));
  for (int a = 0; a < 3; ++a) {  // pi rotations, w = 0
    v.push_back(elementary_quaternion(a, std::numbers::pi_v<T>));
    v.push_back(
        Q::wxyz(T(0), a == 0 ? T(1) : T(0.5), a == 1 ? T(1) : T(0.5), a == 2 ? T(1) : T(0)));
  }
  // Exact lock and offsets 1e-15 .. 1e-3 from it.
  const T lock = conv.tait_bryan() ? std::numbers::pi_v<T> / T(2) : T(0);
  const T lock2 = conv.tait_bryan() ? -std::numbers::pi_v<T> / T(2) : std::numbers::pi_v<T>;
  for (T base : {lock, lock2}) {
    for (T off : {T(0), T(1e-15), T(1e-12), T(1e-9), T(1e-6), T(1e-3)}) {
      for (T sgn : {T(1), T(-1)}) {
        const euler_angles<T> e{T(0.7), base + sgn * off, T(-1.1)};
        v.push_back(to_quaternion(e, conv));
      }
    }
  }
  v.push_back(Q::wxyz(T(3), T(-4), T(0.5), T(2)));            // non-unit
  v.push_back(Q::wxyz(T(-0.2), T(-0.1), T(-0.7), T(-0.3)));   // negative
  v.push_back(Q::wxyz(T(1e-25), T(2e-25), T(0), T(-1e-25)));  // tiny: scalar path rescales
  v.push_back(Q::wxyz(T(1e25), T(0), T(3e25), T(-1e25)));     // huge
  // Every decade of magnitude the type holds, on a lock case and a generic one: the kernel's
  // products of squared norms must neither overflow nor underflow (found by the fuzzer:
  // 1.2e89 * identity gave NaN, 1e-100 * identity a false lock).
  const int max_exp = std::numeric_limits<T>::max_exponent10 - 2;
  for (int e10 = -max_exp; e10 <= max_exp; e10 += 3) {
    const T s = std::pow(T(10), T(e10));
    v.push_back(Q::wxyz(s, T(0), T(0), T(0)));
    v.push_back(Q::wxyz(s * T(0.3), s * T(-0.5), s * T(0.1), s * T(0.8)));
  }
  v.push_back(Q::wxyz(T(0), T(0), T(0), T(0)));
  v.push_back(Q::wxyz(nan, T(0), T(0), T(0)));
  v.push_back(Q::wxyz(T(1), inf, T(0), T(0)));
  v.push_back(Q::wxyz(T(1), T(0), -inf, nan));
  for (int i = 0; i < 40; ++i) {
    const Q q = test::random_unit_quaternion<T>(g);
    v.push_back(i % 3 == 0 ? T(2.5) * q : q);
  }
  return v;
}

/// What the scalar path gives, with the batch's documented handling of abnormal norms
/// (float: see the report on euler_from_quaternion's float thresholds).
template <class T>
euler_result<T> expected(const quaternion<T>& q, euler_convention conv,
                         const euler_options<T>& opt = {}) {
  if (detail::batch_norm_abnormal(q)) {
    return detail::batch_euler_slow(q, conv, opt);
  }
  return to_euler(q, conv, opt);
}

/// How far (rad) the batch's distance to the singularity may lie from the scalar path's: both
/// are accurate to a few eps in absolute terms (to ~1 ulp of the quaternion's components).
template <class T>
constexpr T distance_tolerance = T(8) * std::numeric_limits<T>::epsilon();

/// True if the scalar path's distance lies within distance_tolerance of one of the status
/// thresholds, where the two evaluations may fall on either side of it.
template <class T>
bool at_threshold(const euler_result<T>& r, const euler_options<T>& opt) {
  if (r.status == euler_status::invalid_input) {
    return false;
  }
  const T tol = distance_tolerance<T>;
  return std::fabs(r.distance - opt.singular_threshold) <= tol ||
         std::fabs(r.distance - opt.near_threshold) <= tol;
}

/// The status rule of to_euler applied to a distance.
template <class T>
euler_status status_of(T distance, const euler_options<T>& opt) {
  if (distance <= opt.singular_threshold) {
    return euler_status::singular;
  }
  return distance < opt.near_threshold ? euler_status::near_singular : euler_status::regular;
}

/// The status of a batch Euler -> Euler (or quat -> Euler) element against the scalar result
/// r: the same, except at a threshold, where the batch's own distance decides by the same rule.
template <class T>
void check_status(euler_status st, T dist, const euler_result<T>& r) {
  const euler_options<T> opt{};
  if (at_threshold(r, opt)) {
    CHECK(st == status_of(dist, opt));
  } else {
    REQUIRE(st == r.status);
  }
  if (r.status != euler_status::invalid_input) {
    CHECK(std::fabs(dist - r.distance) <= distance_tolerance<T>);
  }
}

template <class T>
void check_quat2euler(const std::vector<quaternion<T>>& in, std::size_t offset,
                      euler_convention conv, simd_level level) {
  const euler_options<T> opt{};
  const std::size_t n = in.size() - offset;
  const std::span<const quaternion<T>> q(in.data() + offset, n);  // possibly misaligned start
  std::vector<euler_angles<T>> out(n + 1);
  std::vector<euler_status> st(n + 1);
  std::vector<T> dist(n + 1);
  // Outputs also start misaligned (offset 1) to cover unaligned stores.
  const std::size_t done =
      batch::to_euler(q, conv, std::span(out).subspan(1, n), std::span(st).subspan(1, n),
                      std::span(dist).subspan(1, n), {}, level);
  REQUIRE(done == n);
  for (std::size_t i = 0; i < n; ++i) {
    const euler_result<T> r = expected(q[i], conv, opt);
    const euler_angles<T>& e = out[i + 1];
    INFO(to_string(conv) << " level " << batch::to_string(level) << " element " << i << " q = ("
                         << q[i].w << ", " << q[i].x << ", " << q[i].y << ", " << q[i].z << ")");
    // At a threshold the batch's own distance (a different, equally accurate evaluation)
    // decides, by the same rule.
    check_status(st[i + 1], dist[i + 1], r);
    if (r.status == euler_status::invalid_input) {
      CHECK(e == euler_angles<T>{});
      CHECK(std::isnan(dist[i + 1]));
      continue;
    }
    CHECK(test::in_documented_range(e, conv));
    // The rotation is exact everywhere; angles are compared away from the singularity.
    const quaternion<T> back = to_quaternion(e, conv);
    CHECK(rotation_distance(back, q[i]) <= rotation_bound<T>());
    if (r.status == euler_status::regular && sizeof(T) == 8) {
      CHECK(test::max_angle_diff(e, r.angles) <= angle_bound<T>());
    }
    if (r.status == euler_status::singular) {
      CHECK(e.third == T(0));
    }
  }
}

}  // namespace

TEST_CASE("every level the CPU supports resolves to itself", "[batch]") {
  for (simd_level l : all_levels) {
    const simd_level r = batch::resolved_level(l);
    INFO(batch::to_string(l) << " -> " << batch::to_string(r));
    CHECK(static_cast<int>(r) <= static_cast<int>(l));
  }
  CHECK(batch::resolved_level(simd_level::scalar) == simd_level::scalar);
  CHECK(batch::resolved_level(simd_level::automatic) != simd_level::automatic);
#if defined(QUATREGION_BATCH_DISPATCH) && (defined(__x86_64__) || defined(_M_X64))
  // SSE2 is the x86-64 baseline: the component always provides a SIMD level.
  CHECK(batch::resolved_level(simd_level::sse2) == simd_level::sse2);
#endif
  WARN("automatic level on this CPU: " << batch::to_string(batch::resolved_level()));
}

TEMPLATE_TEST_CASE("batch quat -> Euler equals the scalar path (24 conventions)", "[batch]", float,
                   double) {
  auto g = test::make_engine(11);
  for (simd_level level : all_levels) {
    for (euler_convention conv : all_conventions) {
      const auto in = hard_inputs<TestType>(conv, g);
      check_quat2euler<TestType>(in, 0, conv, level);
      check_quat2euler<TestType>(in, 1, conv, level);  // misaligned, other tail length
    }
  }
}

TEMPLATE_TEST_CASE("batch lengths 0, 1, 7, 8, 9, 1000 (tails)", "[batch]", float, double) {
  auto g = test::make_engine(12);
  std::vector<quaternion<TestType>> pool(1001);
  for (auto& q : pool) q = test::random_unit_quaternion<TestType>(g);
  pool[500] = quaternion<TestType>::wxyz(0, 0, 0, 0);  // an invalid element mid-batch
  for (simd_level level : all_levels) {
    for (std::size_t len : {0UL, 1UL, 7UL, 8UL, 9UL, 15UL, 16UL, 17UL, 1000UL}) {
      const std::vector<quaternion<TestType>> in(pool.begin(),
                                                 pool.begin() + static_cast<long>(len));
      check_quat2euler<TestType>(in, 0, parse_convention("ZYX").value(), level);
      check_quat2euler<TestType>(in, 0, parse_convention("zxz").value(), level);
    }
    // Empty spans, and outputs without status/distance.
    std::vector<euler_angles<TestType>> out(7);
    CHECK(batch::to_euler(std::span(pool).first(0), parse_convention("XYZ").value(),
                          std::span(out).first(0), {}, {}, {}, level) == 0);
    CHECK(batch::to_euler(std::span(pool).first(7), parse_convention("XYZ").value(), out, {}, {},
                          {}, level) == 7);
    for (std::size_t i = 0; i < 7; ++i) {
      const auto want = expected(pool[i], parse_convention("XYZ").value()).angles;
      const bool close = test::max_angle_diff(out[i], want) <= angle_bound<TestType>();
      CHECK(close);
    }
  }
}

TEST_CASE("batch quat -> Euler reproduces the mpmath reference data", "[batch]") {
  const auto rows = test::load_euler_reference();
  REQUIRE(rows.size() > 100);
  for (simd_level level : all_levels) {
    for (euler_convention conv : all_conventions) {
      std::vector<quaterniond> q;
      std::vector<const test::reference_row*> ref;
      for (const auto& r : rows) {
        if (r.convention == conv) {
          q.push_back(r.q);
          ref.push_back(&r);
        }
      }
      std::vector<euler_angles<double>> out(q.size());
      std::vector<euler_status> st(q.size());
      batch::to_euler(q, conv, out, st, {}, {}, level);
      for (std::size_t i = 0; i < q.size(); ++i) {
        INFO(ref[i]->name << " level " << batch::to_string(level) << " row " << i);
        CHECK(rotation_distance(to_quaternion(out[i], conv), q[i]) <= 1e-14);
        if (!ref[i]->near_singular) {
          CHECK(test::max_angle_diff(out[i], ref[i]->angles) <= 4e-15);
        }
      }
    }
  }
}

TEMPLATE_TEST_CASE("a whole span gives the bits of one record at a time (chunked loops)", "[batch]",
                   float, double) {
  // The AVX2 and SSE2 kernels run whole chunks of registers one stage at a time, the rest one
  // register at a time, a tail through padded partial loads: every element must come out the
  // same whichever of them converted it.
  using T = TestType;
  using Q = quaternion<T>;
  auto g = test::make_engine(77);
  const std::size_t n = 203;
  std::vector<Q> q(n);
  std::vector<vector3<T>> v(n);
  std::uniform_real_distribution<T> u(T(-3), T(3));
  for (std::size_t i = 0; i < n; ++i) {
    q[i] = test::random_unit_quaternion<T>(g) * (i % 3 == 0 ? T(2.5) : T(1));
    v[i] = vector3<T>(u(g), u(g), u(g));
  }
  q[10] = Q::wxyz(T(0.5), T(0.5), T(0.5), T(0.5));  // gimbal lock of ZYX
  q[40] = Q::wxyz(T(1), T(0), T(0), T(0));
  const auto same = [](const auto& a, const auto& b) {
    return std::memcmp(&a, &b, sizeof(a)) == 0;
  };
  for (simd_level level : all_levels) {
    INFO("level " << batch::to_string(level));
    for (const char* name : {"ZYX", "zxz", "XYZ"}) {
      const euler_convention conv = parse_convention(name).value();
      std::vector<euler_angles<T>> e(n);
      std::vector<euler_status> st(n);
      std::vector<T> d(n);
      REQUIRE(batch::to_euler(q, conv, e, st, d, {}, level) == n);
      for (std::size_t i = 0; i < n; ++i) {
        euler_angles<T> e1{};
        euler_status s1{};
        T d1{};
        REQUIRE(batch::to_euler(std::span(q).subspan(i, 1), conv, std::span(&e1, 1),
                                std::span(&s1, 1), std::span(&d1, 1), {}, level) == 1);
        INFO(name << " element " << i);
        CHECK(same(e[i], e1));
        CHECK(s1 == st[i]);
        CHECK(same(d[i], d1));
      }
    }
    std::vector<matrix3<T>> m(n);
    REQUIRE(batch::to_matrix(q, m, level) == n);
    std::vector<Q> back(n);
    REQUIRE(batch::to_quaternion(std::span<const matrix3<T>>(m), back, level) == n);
    std::vector<vector3<T>> r(n);
    REQUIRE(batch::rotate(q, v, r, level) == n);
    for (std::size_t i = 0; i < n; ++i) {
      INFO("element " << i);
      matrix3<T> m1;
      REQUIRE(batch::to_matrix(std::span(q).subspan(i, 1), std::span(&m1, 1), level) == 1);
      CHECK(same(m[i], m1));
      Q b1;
      REQUIRE(batch::to_quaternion(std::span<const matrix3<T>>(m).subspan(i, 1), std::span(&b1, 1),
                                   level) == 1);
      CHECK(same(back[i], b1));
      vector3<T> r1;
      REQUIRE(batch::rotate(std::span(q).subspan(i, 1), std::span(v).subspan(i, 1),
                            std::span(&r1, 1), level) == 1);
      CHECK(same(r[i], r1));
    }
  }
}

TEMPLATE_TEST_CASE("batch Euler -> quat, Euler -> Euler, quat <-> matrix equal the scalar path",
                   "[batch]", float, double) {
  using T = TestType;
  auto g = test::make_engine(13);
  const T eps = std::numeric_limits<T>::epsilon();
  for (simd_level level : all_levels) {
    for (euler_convention conv : all_conventions) {
      const std::size_t n = 37;
      std::vector<euler_angles<T>> e(n);
      for (auto& a : e) a = test::random_angles<T>(g, conv);
      e[0] = {};
      e[1] = {T(0), conv.tait_bryan() ? std::numbers::pi_v<T> / T(2) : T(0), T(0.3)};
      e[2] = {std::numbers::pi_v<T>, T(0), -std::numbers::pi_v<T>};
      std::vector<quaternion<T>> q(n);
      REQUIRE(batch::to_quaternion(e, conv, q, level) == n);
      for (std::size_t i = 0; i < n; ++i) {
        const quaternion<T> s = to_quaternion(e[i], conv);
        INFO(to_string(conv) << " level " << batch::to_string(level) << " i " << i);
        CHECK(std::fabs(q[i].w - s.w) <= T(8) * eps);
        CHECK(std::fabs(q[i].x - s.x) <= T(8) * eps);
        CHECK(std::fabs(q[i].y - s.y) <= T(8) * eps);
        CHECK(std::fabs(q[i].z - s.z) <= T(8) * eps);
        CHECK(q[i].w >= T(0));
      }
      // Euler -> Euler into a different convention, with invalid angles mixed in.
      const euler_convention to =
          all_conventions[(static_cast<std::size_t>(conv.sequence) * 7 + 5) % 24];
      e[5].second = std::numeric_limits<T>::quiet_NaN();
      e[6].first = std::numeric_limits<T>::infinity();
      std::vector<euler_angles<T>> c(n);
      std::vector<euler_status> st(n);
      std::vector<T> dist(n);
      REQUIRE(batch::convert(e, conv, to, c, st, dist, {}, level) == n);
      for (std::size_t i = 0; i < n; ++i) {
        const euler_result<T> r = convert(e[i], conv, to);
        INFO(to_string(conv) << " -> " << to_string(to) << " level " << batch::to_string(level)
                             << " i " << i);
        check_status(st[i], dist[i], r);
        if (r.status == euler_status::invalid_input) {
          CHECK(c[i] == euler_angles<T>{});
          CHECK(std::isnan(dist[i]));
          continue;
        }
        CHECK(rotation_distance(to_quaternion(c[i], to), to_quaternion(e[i], conv)) <=
              rotation_bound<T>());
      }
      // quat -> matrix -> quat.
      std::vector<matrix3<T>> m(n);
      REQUIRE(batch::to_matrix(q, m, level) == n);
      std::vector<quaternion<T>> back(n);
      REQUIRE(batch::to_quaternion(m, back, level) == n);
      for (std::size_t i = 0; i < n; ++i) {
        const matrix3<T> ms = to_matrix(q[i]);
        CHECK((m[i] - ms).cwiseAbs().maxCoeff() <= T(8) * eps);
        const quaternion<T> qs = to_quaternion(ms);
        CHECK(std::fabs(back[i].w - qs.w) <= T(16) * eps);
        CHECK(std::fabs(back[i].x - qs.x) <= T(16) * eps);
        CHECK(std::fabs(back[i].y - qs.y) <= T(16) * eps);
        CHECK(std::fabs(back[i].z - qs.z) <= T(16) * eps);
        CHECK(rotation_distance(back[i], q[i]) <= T(8) * rotation_bound<T>());
      }
    }
  }
}

TEST_CASE("batch Euler -> Euler at the float lock threshold: the batch's distance decides",
          "[batch]") {
  // A CI fuzz finding (fuzz/corpus/euler/seed_04): through the scalar path's quaternion (libm
  // sin/cos) the distance to the lock is 5.07e-7, 0.25 eps above the float singular threshold
  // (4 eps = 4.77e-7): near_singular; through the kernels' (xsimd sincos) it is 4.23e-7:
  // singular. Both are right to an eps; each status must follow its own distance.
  const euler_convention from{euler_sequence::yzy, rotation_frame::intrinsic};
  const euler_convention to{euler_sequence::xyz, rotation_frame::intrinsic};
  const std::vector<euler_angles<float>> e{{std::bit_cast<float>(0x3FC90FDBU),
                                            std::bit_cast<float>(0xFE7F0001U),
                                            std::bit_cast<float>(0x34F22ED6U)}};
  const euler_result<float> r = convert(e[0], from, to);
  REQUIRE(r.status == euler_status::near_singular);
  REQUIRE(at_threshold(r, euler_options<float>{}));
  for (simd_level level : all_levels) {
    INFO("level " << batch::to_string(level));
    std::vector<euler_angles<float>> out(1);
    std::vector<euler_status> st(1);
    std::vector<float> dist(1);
    REQUIRE(batch::convert(e, from, to, out, st, dist, {}, level) == 1);
    check_status(st[0], dist[0], r);
    CHECK(rotation_distance(to_quaternion(out[0], to), to_quaternion(e[0], from)) <=
          rotation_bound<float>());
    if (st[0] == euler_status::singular) {
      CHECK(out[0].third == 0.0F);
    }
  }
}

TEST_CASE("batch quat -> Euler honours the options (scipy-compatible threshold)", "[batch]") {
  const auto opt = euler_options<double>::scipy_compatible();
  const euler_convention conv = parse_convention("ZYX").value();
  std::vector<quaterniond> q;
  for (double off : {0.0, 1e-9, 5e-8, 2e-7, 1e-3}) {
    q.push_back(to_quaternion(euler_angles<double>{0.4, std::numbers::pi / 2 - off, 0.2}, conv));
  }
  for (simd_level level : all_levels) {
    std::vector<euler_angles<double>> out(q.size());
    std::vector<euler_status> st(q.size());
    batch::to_euler(q, conv, out, st, {}, opt, level);
    for (std::size_t i = 0; i < q.size(); ++i) {
      const auto r = to_euler(q[i], conv, opt);
      CHECK(st[i] == r.status);
      CHECK(test::max_angle_diff(out[i], r.angles) <= 1e-12);
    }
    CHECK(st[0] == euler_status::singular);
    CHECK(st[2] == euler_status::singular);
    CHECK(st[3] == euler_status::near_singular);
  }
}

TEMPLATE_TEST_CASE("batch spans of several MiB (non-temporal stores, alignment prologue)",
                   "[batch]", float, double) {
  using T = TestType;
  // Outputs of >= 4 MiB take the streaming path on AVX-512; start them at several alignments
  // so the prologue length varies. Checked: the first and last 200 elements and every 13th
  // (13 is prime to the lane counts, so every lane position of the streaming blocks is seen).
  const std::size_t n = (std::size_t(4) << 20) / (3 * sizeof(T)) + 37;
  auto g = test::make_engine(14);
  std::vector<quaternion<T>> pool(4099);  // a random pool, repeated (cheap in Debug builds)
  for (auto& x : pool) x = test::random_unit_quaternion<T>(g);
  std::vector<quaternion<T>> q(n);
  for (std::size_t i = 0; i < n; ++i) q[i] = pool[i % pool.size()];
  q[n / 2] = quaternion<T>::wxyz(T(0), T(0), T(0), T(0));  // the scalar fallback mid-span
  const euler_convention conv = parse_convention("ZXZ").value();
  const auto checked = [](std::size_t i, std::size_t len) {
    return i < 200 || i + 200 >= len || i % 13 == 0;
  };
  for (simd_level level : {simd_level::automatic}) {
    for (std::size_t shift : {0UL, 1UL}) {
      std::vector<euler_angles<T>> out(n + shift);
      std::vector<euler_status> st(n);
      REQUIRE(batch::to_euler(q, conv, std::span(out).subspan(shift, n), st, {}, {}, level) == n);
      std::size_t bad = 0;
      for (std::size_t i = 0; i < n; ++i) {
        if (!checked(i, n) && i != n / 2) {
          continue;
        }
        const euler_result<T> r = expected(q[i], conv);
        bad += (st[i] == r.status && (r.status == euler_status::invalid_input
                                          ? out[shift + i] == euler_angles<T>{}
                                          : rotation_distance(to_quaternion(out[shift + i], conv),
                                                              q[i]) <= rotation_bound<T>()))
                   ? 0U
                   : 1U;
      }
      INFO("level " << batch::to_string(level) << " shift " << shift);
      CHECK(bad == 0);
    }
    // Euler -> quaternion on the same scale (4 MiB of quaternions).
    const std::size_t m = (std::size_t(4) << 20) / (4 * sizeof(T)) + 21;
    std::vector<euler_angles<T>> epool(4099);
    for (auto& a : epool) a = test::random_angles<T>(g, conv);
    std::vector<euler_angles<T>> e(m);
    for (std::size_t i = 0; i < m; ++i) e[i] = epool[i % epool.size()];
    for (std::size_t shift : {0UL, 1UL}) {
      std::vector<quaternion<T>> qq(m + shift);
      REQUIRE(batch::to_quaternion(e, conv, std::span(qq).subspan(shift, m), level) == m);
      std::size_t bad = 0;
      for (std::size_t i = 0; i < m; ++i) {
        if (!checked(i, m)) {
          continue;
        }
        const quaternion<T> s = to_quaternion(e[i], conv);
        const quaternion<T>& b = qq[shift + i];
        const T eps8 = T(8) * std::numeric_limits<T>::epsilon();
        bad += (std::fabs(b.w - s.w) <= eps8 && std::fabs(b.x - s.x) <= eps8 &&
                std::fabs(b.y - s.y) <= eps8 && std::fabs(b.z - s.z) <= eps8)
                   ? 0U
                   : 1U;
      }
      INFO("level " << batch::to_string(level) << " shift " << shift);
      CHECK(bad == 0);
    }
  }
}

#if defined(QUATREGION_TEST_KERNELS)
// The kernels' arctangent on the instruction set of this TU (xsimd's default architecture):
// quadrants, signed zeros and accuracy against std::atan2, including the octant boundaries.
TEMPLATE_TEST_CASE("batch kernels' atan2 agrees with std::atan2 within 2 ulp of pi", "[batch]",
                   float, double) {
  using T = TestType;
  using A = xsimd::default_arch;
  using V = xsimd::batch<T, A>;
  constexpr std::size_t W = V::size;
  auto g = test::make_engine(15);
  std::uniform_real_distribution<T> u(T(-2), T(2));
  std::vector<T> ys, xs;
  const T z = T(0);
  for (T y : {z, -z, T(1), T(-1)}) {
    for (T x : {z, -z, T(1), T(-1)}) {
      if (y == z && x == z) {
        continue;  // atan2(0, 0) is outside the kernels' domain (such lanes are not used)
      }
      ys.push_back(y);
      xs.push_back(x);
    }
  }
  const T t8 = std::tan(std::numbers::pi_v<T> / T(8));
  for (T r : {t8, std::nextafter(t8, T(0)), std::nextafter(t8, T(1)), T(1), T(1e-30), T(3e-8)}) {
    for (int q = 0; q < 8; ++q) {  // the ratio r and 1/r in every quadrant
      const T a = (q & 4) ? T(1) : r;
      const T b = (q & 4) ? r : T(1);
      ys.push_back((q & 1) ? -a : a);
      xs.push_back((q & 2) ? -b : b);
    }
  }
  for (int i = 0; i < 20000; ++i) {
    ys.push_back(u(g));
    xs.push_back(u(g));
  }
  while (ys.size() % W != 0) {
    ys.push_back(T(1));
    xs.push_back(T(1));
  }
  const T tol = T(2) * std::numbers::pi_v<T> * std::numeric_limits<T>::epsilon() / T(2);
  T worst = 0;
  for (std::size_t i = 0; i < ys.size(); i += W) {
    alignas(64) T out[W];
    detail::simd::fast_atan2<T, A>(V::load_unaligned(&ys[i]), V::load_unaligned(&xs[i]))
        .store_aligned(out);
    for (std::size_t l = 0; l < W; ++l) {
      const T want = std::atan2(ys[i + l], xs[i + l]);
      INFO("atan2(" << ys[i + l] << ", " << xs[i + l] << ") = " << want << ", kernel " << out[l]);
      REQUIRE(std::signbit(out[l]) == std::signbit(want));
      worst = std::fmax(worst, std::fabs(out[l] - want));
    }
  }
  CHECK(worst <= tol);
  WARN("max |kernel atan2 - std::atan2| = " << worst);
}
#endif
