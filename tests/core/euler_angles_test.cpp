// Tests for include/quatregion/euler_angles.hpp: all 24 conventions, both directions,
// against mpmath reference data, with singularities as data.
#include <cmath>
#include <limits>
#include <numbers>
#include <quatregion/euler_angles.hpp>
#include <string>

#include "support/approx.hpp"
#include "support/catch.hpp"
#include "support/random.hpp"
#include "support/reference.hpp"

using namespace quatregion;
using namespace quatregion::test;

namespace {
constexpr double pi = std::numbers::pi;

// Exact product definition (Eq. 26), written independently of the library's fast path.
template <class T>
quaternion<T> by_definition(const euler_angles<T>& e, euler_convention c) {
  const auto a = c.axes();
  const auto q1 = elementary_quaternion(static_cast<int>(a[0]), e.first);
  const auto q2 = elementary_quaternion(static_cast<int>(a[1]), e.second);
  const auto q3 = elementary_quaternion(static_cast<int>(a[2]), e.third);
  return c.intrinsic() ? q1 * q2 * q3 : q3 * q2 * q1;
}
}  // namespace

TEST_CASE("reference data: angle error <= 4e-15 away from lock, rotation error <= 1e-14 everywhere",
          "[euler][reference]") {
  const auto rows = load_euler_reference();
  REQUIRE(rows.size() > 5000);
  double worst_angle = 0;
  double worst_rot = 0;
  for (const auto& r : rows) {
    INFO(r.name << " q = " << r.q.w << " " << r.q.x << " " << r.q.y << " " << r.q.z);
    const auto res = to_euler(r.q, r.convention);
    REQUIRE(res.ok());
    CHECK(in_documented_range(res.angles, r.convention));
    const double rot = rotation_distance(r.q, to_quaternion(res.angles, r.convention));
    worst_rot = std::fmax(worst_rot, rot);
    CHECK(rot <= 1e-14);
    if (!r.near_singular) {
      const double d = max_angle_diff(res.angles, r.angles);
      worst_angle = std::fmax(worst_angle, d);
      CHECK(d <= 4e-15);
      CHECK(res.status == euler_status::regular);
    }
  }
  WARN("worst angle error " << worst_angle << " rad, worst rotation error " << worst_rot << " rad");
}

TEST_CASE("Euler -> quaternion is the product of single-axis quaternions (Eq. 26)", "[euler]") {
  auto g = make_engine(11);
  for (euler_convention c : all_conventions) {
    for (int n = 0; n < 50; ++n) {
      const auto e = random_angles<double>(g, c);
      const auto q = to_quaternion(e, c);
      CHECK(q.w >= 0);
      CHECK(std::fabs(norm(q) - 1) < 1e-15);
      CHECK(rotation_distance(q, by_definition(e, c)) < 1e-15);
    }
  }
  // Extrinsic abc (a1, a2, a3) equals intrinsic CBA (a3, a2, a1).
  const euler_angles<double> e{0.4, -0.3, 1.2};
  const euler_convention ex{euler_sequence::xyz, rotation_frame::extrinsic};
  const euler_angles<double> rev{1.2, -0.3, 0.4};
  CHECK(rotation_distance(to_quaternion(e, ex), to_quaternion(rev, ex.reversed())) < 1e-15);
}

TEST_CASE("compile-time and run-time conventions agree", "[euler]") {
  const euler_angles<double> e{0.4, -0.3, 1.2};
  CHECK(to_quaternion<intrinsic_zyx>(e) == to_quaternion(e, intrinsic_zyx::convention));
  CHECK(to_quaternion<extrinsic_zxz>(e) == to_quaternion(e, extrinsic_zxz::convention));
  const auto q = to_quaternion<intrinsic_yxy>(e);
  CHECK(to_euler<intrinsic_yxy>(q).angles == to_euler(q, intrinsic_yxy::convention).angles);
  CHECK(to_euler<extrinsic_xzy>(q).angles == to_euler(q, extrinsic_xzy::convention).angles);
}

TEMPLATE_TEST_CASE("round trips for all 24 conventions", "[euler]", float, double, long double) {
  using T = TestType;
  const T rot_tol = std::is_same_v<T, float> ? T(2e-6) : T(1e-14);
  auto g = make_engine(12);
  for (euler_convention c : all_conventions) {
    INFO(to_string(c));
    for (int n = 0; n < 200; ++n) {
      const auto q = random_unit_quaternion<T>(g);
      const auto r = to_euler(q, c);
      REQUIRE(r.ok());
      CHECK(in_documented_range(r.angles, c));
      CHECK(rotation_distance(q, to_quaternion(r.angles, c)) <= rot_tol);
      // angles -> q -> angles reproduces the angles (away from lock)
      const auto e = random_angles<T>(g, c);
      const auto r2 = to_euler(to_quaternion(e, c), c);
      if (r2.status == euler_status::regular) {
        CHECK(max_angle_diff(r2.angles, e) <=
              T(4096) * std::numeric_limits<T>::epsilon() / r2.distance);
      }
    }
  }
}

TEST_CASE("quaternion -> Euler is invariant under scale and sign", "[euler]") {
  auto g = make_engine(13);
  for (euler_convention c : all_conventions) {
    for (int n = 0; n < 50; ++n) {
      const auto q = random_unit_quaternion<double>(g);
      const auto a = to_euler(q, c).angles;
      // Positive powers of two scale exactly: bit-identical angles.
      for (double s : {0x1p500, 0x1p-600, 0x1p-1000}) {
        CHECK(max_angle_diff(to_euler(s * q, c).angles, a) == 0.0);
      }
      // Other scales round the components: a few ulps, amplified near lock.
      const auto r = to_euler(q, c);
      for (double s : {-1.0, 3.0, -1e-3, 1e150, 1e-160, -1e300}) {
        // Component rounding (1 ulp) moves the outer angles by ~eps / distance; wrapping by 2 pi
        // adds a few ulps of pi.
        INFO("scale " << s << ", distance " << r.distance);
        CHECK(max_angle_diff(to_euler(s * q, c).angles, a) <= 4e-15 + 1e-15 / r.distance);
      }
    }
  }
}

TEST_CASE("zero, NaN and infinite input give invalid_input, never NaN angles", "[euler]") {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const double inf = std::numeric_limits<double>::infinity();
  for (euler_convention c : all_conventions) {
    for (const auto& q : {quaterniond::wxyz(0, 0, 0, 0), quaterniond::wxyz(nan, 0, 0, 0),
                          quaterniond::wxyz(1, inf, 0, 0), quaterniond::wxyz(0, 0, -inf, 0),
                          quaterniond::wxyz(1, 0, 0, nan)}) {
      const auto r = to_euler(q, c);
      CHECK(r.status == euler_status::invalid_input);
      CHECK_FALSE(r.ok());
      CHECK(r.angles == euler_angles<double>{0, 0, 0});
    }
    CHECK(convert(euler_angles<double>{nan, 0, 0}, c, c).status == euler_status::invalid_input);
  }
  // Denormal-sized but non-zero input is a valid rotation.
  const auto tiny = to_euler(quaterniond::wxyz(0, 0, 0, 5e-320), intrinsic_zyx::convention);
  CHECK(tiny.ok());
  CHECK(std::fabs(tiny.angles.first) == Approx(pi));
}

TEST_CASE("exact gimbal lock: third angle 0, status singular, rotation exact",
          "[euler][singular]") {
  auto g = make_engine(14);
  std::uniform_real_distribution<double> u(-pi, pi);
  for (euler_convention c : all_conventions) {
    INFO(to_string(c));
    const std::array<double, 2> locks =
        c.tait_bryan() ? std::array<double, 2>{pi / 2, -pi / 2} : std::array<double, 2>{0.0, pi};
    for (double mid : locks) {
      for (int n = 0; n < 20; ++n) {
        const euler_angles<double> e{u(g), mid, u(g)};
        const auto q = to_quaternion(e, c);
        const auto r = to_euler(q, c);
        CHECK(r.status == euler_status::singular);
        CHECK(r.angles.third == 0.0);
        CHECK(r.distance <= default_singular_threshold<double>);
        CHECK(in_documented_range(r.angles, c));
        CHECK(rotation_distance(q, to_quaternion(r.angles, c)) <= 1e-14);
      }
    }
  }
}

TEST_CASE("near gimbal lock (1e-15 .. 1e-3 rad): the rotation stays exact", "[euler][singular]") {
  auto g = make_engine(15);
  std::uniform_real_distribution<double> u(-pi, pi);
  double worst = 0;
  for (euler_convention c : all_conventions) {
    INFO(to_string(c));
    const std::array<double, 2> locks =
        c.tait_bryan() ? std::array<double, 2>{pi / 2, -pi / 2} : std::array<double, 2>{0.0, pi};
    for (double lock : locks) {
      for (double off : {1e-15, 1e-13, 1e-11, 1e-9, 1e-7, 1e-5, 1e-3}) {
        for (double side : {-1.0, 1.0}) {
          const euler_angles<double> e{u(g), lock + side * off, u(g)};
          const auto q = to_quaternion(e, c);
          const auto r = to_euler(q, c);
          REQUIRE(r.ok());
          CHECK(in_documented_range(r.angles, c));
          const double rot = rotation_distance(q, to_quaternion(r.angles, c));
          worst = std::fmax(worst, rot);
          CHECK(rot <= 1e-14);
          // The reported distance is the true one (to rounding of the input angles).
          CHECK(std::fabs(r.distance - off) <= 1e-15 + 1e-9 * off);
          if (off < 1e-6 && r.status != euler_status::singular) {
            CHECK(r.status == euler_status::near_singular);
          }
          if (off > 1e-5) {
            CHECK(r.status == euler_status::regular);
          }
        }
      }
    }
  }
  WARN("worst rotation error near lock: " << worst << " rad");
}

TEST_CASE("float near gimbal lock: rotation error <= 2e-6", "[euler][singular]") {
  auto g = make_engine(16);
  std::uniform_real_distribution<float> u(-3.1f, 3.1f);
  for (euler_convention c : all_conventions) {
    const float lock = c.tait_bryan() ? std::numbers::pi_v<float> / 2 : 0.0f;
    for (float off : {0.0f, 1e-7f, 1e-5f, 1e-3f}) {
      const euler_angles<float> e{u(g), lock + off, u(g)};
      const auto q = to_quaternion(e, c);
      const auto r = to_euler(q, c);
      CHECK(rotation_distance(q, to_quaternion(r.angles, c)) <= 2e-6f);
      CHECK(in_documented_range(r.angles, c));
    }
  }
}

TEST_CASE("scipy-compatible policy zeroes the third angle within 1e-7 rad", "[euler][singular]") {
  const euler_convention c = intrinsic_zyx::convention;
  const euler_angles<double> e{0.3, pi / 2 - 1e-9, 0.2};
  const auto q = to_quaternion(e, c);
  const auto exact = to_euler(q, c);
  CHECK(exact.status == euler_status::near_singular);
  CHECK(exact.angles.third == Approx(0.2).margin(1e-6));
  const auto sc = to_euler(q, c, euler_options<double>::scipy_compatible());
  CHECK(sc.status == euler_status::singular);
  CHECK(sc.angles.third == 0.0);
  CHECK(rotation_distance(q, to_quaternion(sc.angles, c)) <= 2e-9);
}

TEST_CASE("ranges are half-open: -pi is reported as +pi", "[euler]") {
  for (euler_convention c : all_conventions) {
    const euler_angles<double> e{pi, c.tait_bryan() ? 0.3 : 1.0, pi};
    const auto r = to_euler(to_quaternion(e, c), c);
    CHECK(in_documented_range(r.angles, c));
    CHECK(r.angles.first > -pi);
    CHECK(r.angles.third > -pi);
  }
  // identity: all zero
  for (euler_convention c : all_conventions) {
    const auto r = to_euler(quaterniond::identity(), c);
    CHECK(rotation_distance(quaterniond::identity(), to_quaternion(r.angles, c)) == 0.0);
    if (c.tait_bryan()) {
      CHECK(r.angles == euler_angles<double>{0, 0, 0});
    }
  }
}

TEST_CASE("the alternate solution is the same rotation", "[euler]") {
  auto g = make_engine(17);
  for (euler_convention c : all_conventions) {
    for (int n = 0; n < 50; ++n) {
      const auto q = random_unit_quaternion<double>(g);
      const auto a = to_euler(q, c).angles;
      const auto b = alternate_solution(a, c);
      CHECK(rotation_distance(q, to_quaternion(b, c)) <= 1e-14);
      CHECK(max_angle_diff(a, b) > 1e-3);
    }
  }
}

TEST_CASE("closest-to-reference keeps a time series continuous", "[euler]") {
  const euler_convention c = intrinsic_zyx::convention;
  // Yaw sweeps through +-180 degrees: the closest solution unwraps it.
  euler_angles<double> prev{3.0, 0.2, 0.1};
  for (int k = 0; k < 40; ++k) {
    const euler_angles<double> truth{3.0 + 0.05 * k, 0.2, 0.1};
    const auto q = to_quaternion(truth, c);
    const auto r = to_euler_closest(q, c, prev);
    CHECK(max_angle_diff(r.angles, truth) < 1e-13);
    CHECK(std::fabs(r.angles.first - truth.first) < 1e-12);  // unwrapped, not folded
    prev = r.angles;
  }
  // Pitch passes over 90 degrees: the alternate branch continues the motion.
  prev = {0.5, 1.4, 0.2};
  const auto q = to_quaternion(euler_angles<double>{0.5, 1.6, 0.2}, c);  // beyond +90
  const auto r = to_euler_closest(q, c, prev);
  CHECK(r.angles.second == Approx(1.6).margin(1e-12));
  CHECK(r.angles.first == Approx(0.5).margin(1e-12));
  // At exact lock the free split follows the reference's third angle.
  const auto ql = to_quaternion(euler_angles<double>{0.7, pi / 2, 0.3}, c);
  const auto rl = to_euler_closest(ql, c, euler_angles<double>{0.69, 1.57, 0.31});
  CHECK(rl.status == euler_status::singular);
  CHECK(rl.angles.third == Approx(0.31));
  CHECK(rotation_distance(ql, to_quaternion(rl.angles, c)) < 1e-14);
}

TEST_CASE("Euler -> Euler between any two conventions (intra-Euler conversion)", "[euler]") {
  auto g = make_engine(18);
  for (euler_convention from : all_conventions) {
    for (euler_convention to : all_conventions) {
      const auto e = random_angles<double>(g, from);
      const auto r = convert(e, from, to);
      REQUIRE(r.ok());
      CHECK(in_documented_range(r.angles, to));
      CHECK(rotation_distance(to_quaternion(e, from), to_quaternion(r.angles, to)) <= 1e-14);
    }
  }
  // extrinsic xyz (roll, pitch, yaw) -> intrinsic ZYX (yaw, pitch, roll)
  const auto r = convert(euler_angles<double>{0.1, 0.2, 0.3}, extrinsic_xyz::convention,
                         intrinsic_zyx::convention);
  CHECK(r.angles.first == Approx(0.3));
  CHECK(r.angles.second == Approx(0.2));
  CHECK(r.angles.third == Approx(0.1));
}

TEST_CASE("Eq. 27 is Q_Z Q_Y Q_X, i.e. intrinsic ZYX (gamma, beta, alpha) (pinned)",
          "[euler][paper]") {
  const double al = 0.3, be = -0.4, ga = 1.1;
  const double ca = std::cos(al / 2), sa = std::sin(al / 2), cb = std::cos(be / 2),
               sb = std::sin(be / 2), cg = std::cos(ga / 2), sg = std::sin(ga / 2);
  // Eq. 27 as printed (with the paper's components).
  const auto eq27 = quaterniond::wxyz(cb * cg * ca + sb * sg * sa, cb * cg * sa - sb * sg * ca,
                                      cg * sb * ca + cb * sg * sa, cb * sg * ca - cg * sb * sa);
  const auto zyx = to_quaternion(euler_angles<double>{ga, be, al}, intrinsic_zyx::convention);
  CHECK(rotation_distance(eq27, zyx) < 1e-15);
  // ... and not the literal Q_X Q_Y Q_Z its label says.
  const auto xyz = to_quaternion(euler_angles<double>{al, be, ga}, intrinsic_xyz::convention);
  CHECK(rotation_distance(eq27, xyz) > 0.1);
}

TEMPLATE_TEST_CASE("invalid and extreme-magnitude input in every scalar type", "[euler]", float,
                   double, long double) {
  using T = TestType;
  const T inf = std::numeric_limits<T>::infinity();
  const euler_convention c = intrinsic_zyx::convention;
  CHECK(to_euler(quaternion<T>::wxyz(0, 0, 0, 0), c).status == euler_status::invalid_input);
  CHECK(to_euler(quaternion<T>::wxyz(1, inf, 0, 0), c).status == euler_status::invalid_input);
  CHECK(to_euler(quaternion<T>::wxyz(std::numeric_limits<T>::quiet_NaN(), 0, 0, 0), c).status ==
        euler_status::invalid_input);
  // Near the top and bottom of T's range the result is still the rotation (143.13 deg about y).
  const T big = std::numeric_limits<T>::max() / T(8);
  const T small = std::numeric_limits<T>::min() * T(16);
  for (T s : {big, small, T(1e20), T(1e-20)}) {
    const auto q = quaternion<T>::wxyz(s / T(3), T(0), s, T(0));
    const auto r = to_euler(q, c);
    INFO("scale " << s);
    REQUIRE(r.ok());
    const auto expected = quat_y(T(2) * std::atan2(T(3), T(1)));
    CHECK(rotation_distance(expected, to_quaternion(r.angles, c)) <= T(1e-5));
  }
}

TEST_CASE("huge angles give the correctly reduced rotation (issue 11, item 6)", "[euler]") {
  const euler_convention zyx = parse_convention("ZYX").value();
  const Eigen::Vector3d x(1, 0, 0);
  // Radians: the half angle a / 2 is exact and sin/cos reduce exactly, so the quaternion of
  // a turns x to (cos a, sin a, 0), where cos and sin reduce the full angle independently.
  // (A wrong reduction of either would disagree at the 1e-1 level, not 1e-15.)
  auto g = test::make_engine(6);
  std::uniform_real_distribution<double> mant(1.0, 2.0);
  std::vector<double> angles = {1e22,   415051741658464911360.0, 1e300,        1.7e308,
                                -1e200, std::ldexp(1.0, 1000),   3.6e13 + 90.0};
  for (int i = 0; i < 200; ++i) {
    angles.push_back(std::ldexp(mant(g), 30 + i * 5 % 990));
  }
  for (double a : angles) {
    INFO("a = " << a);
    const quaterniond q = to_quaternion(euler_angles<double>{a, 0, 0}, zyx);
    const Eigen::Vector3d r = rotate(q, x);
    // rotate() rounds a few times on the way (its bound is a few ulp of |v| = 1): 1e-15.
    CHECK(std::fabs(r.x() - std::cos(a)) < 1e-15);
    CHECK(std::fabs(r.y() - std::sin(a)) < 1e-15);
    CHECK(std::fabs(r.z()) == 0.0);
    CHECK(std::fabs(squared_norm(q) - 1) < 4e-16);
  }
  // Degrees: reduce in degrees first (exact), then convert.
  const double turns = 415051741658464911360.0;  // 360 * 2^60
  CHECK(to_quaternion(euler_angles<double>{deg_to_rad(reduce_degrees(turns)), 0, 0}, zyx) ==
        quaterniond::identity());
  const quaterniond q90 =
      to_quaternion(euler_angles<double>{deg_to_rad(reduce_degrees(3.6e13 + 90.0)), 0, 0}, zyx);
  CHECK(rotation_distance(q90, quat_z(std::numbers::pi / 2)) == 0.0);
  // The unreduced conversion is the defect the helper exists for.
  CHECK(rotation_distance(to_quaternion(euler_angles<double>{deg_to_rad(turns), 0, 0}, zyx),
                          quaterniond::identity()) > 0.01);
}
