// "Any non-zero scale" (issue 11, item 1) for every scale-invariant function of the core:
// norm, try_normalized, normalized, to_matrix, rotate, rotate_via_matrix, sandwich, to_euler,
// from the smallest subnormal to the largest finite value, in float and double, single
// scales and mixed scales. The reference is the same function in a wider type (long double
// for double, double for float), where these inputs are in the everyday range and take the
// plain formulas: an independent computation, not the rescale under test.
#include <cmath>
#include <limits>
#include <quatregion/euler_angles.hpp>
#include <quatregion/quaternion.hpp>
#include <quatregion/rotation_matrix.hpp>
#include <quatregion/scaling.hpp>
#include <random>
#include <vector>

#include "support/catch.hpp"
#include "support/random.hpp"

using namespace quatregion;

namespace {

template <class T>
using wide_t = std::conditional_t<sizeof(T) == 4, double, long double>;

/// Magnitudes of the list for double (5e-324, 1e-310, 1e-170, 1e200, 1.7e308) and
/// their float counterparts, plus the everyday 1.
template <class T>
std::vector<T> extreme_scales() {
  using L = std::numeric_limits<T>;
  if constexpr (sizeof(T) == 8) {
    return {L::denorm_min(), T(1e-310), T(1e-170), T(1), T(1e200), T(1.7e308), L::max()};
  } else {
    return {L::denorm_min(), T(1e-40F), T(1e-25F), T(1), T(1e25F), T(3.4e38F), L::max()};
  }
}

/// Quaternions of every extreme scale: each unit direction times each scale (rounded, so
/// at subnormal scales the direction itself changes: the reference sees the same rounded
/// components), single components, and mixed scales (a huge component with a tiny one).
template <class T>
std::vector<quaternion<T>> extreme_quaternions() {
  using Q = quaternion<T>;
  std::vector<Q> out;
  auto g = test::make_engine(11);
  std::vector<Q> dirs = {Q::wxyz(1, 0, 0, 0),       Q::wxyz(0, 1, 0, 0), Q::wxyz(0, 0, 1, 0),
                         Q::wxyz(0, 0, 0, 1),       Q::wxyz(1, 0, 0, 1), Q::wxyz(1, 1, 1, 1),
                         Q::wxyz(-1, 0.5, -0.25, 2)};
  for (int i = 0; i < 8; ++i) {
    dirs.push_back(test::random_unit_quaternion<T>(g));
  }
  const T big = std::numeric_limits<T>::max();
  for (T s : extreme_scales<T>()) {
    for (const Q& d : dirs) {
      // d's components are at most 2 in magnitude: keep s * d finite.
      const T k = s > big / T(4) ? s / T(2) : s;
      const Q q = Q::wxyz(k * d.w, k * d.x, k * d.y, k * d.z);
      if (is_finite(q) && squared_norm(q.template cast<wide_t<T>>()) > 0) {
        out.push_back(q);
      }
    }
  }
  const T tiny = std::numeric_limits<T>::denorm_min();
  const T sub = sizeof(T) == 8 ? T(1e-310) : T(1e-40F);
  // Mixed scales: the largest component decides; the tiny one must not spoil anything.
  out.push_back(Q::wxyz(1, sub, 0, 0));
  out.push_back(Q::wxyz(big, tiny, 0, 0));
  out.push_back(Q::wxyz(big, 0, 0, big));
  out.push_back(Q::wxyz(tiny, tiny, tiny, tiny));
  out.push_back(Q::wxyz(0, tiny, 0, 0));
  out.push_back(Q::wxyz(big / T(2), -big / T(3), T(1), sub));
  out.push_back(Q::wxyz(sub, T(3) * sub, -T(2) * sub, tiny));
  return out;
}

template <class T>
constexpr T tolerance() {
  return T(16) * std::numeric_limits<T>::epsilon();
}

template <class T, class W>
T max_abs_diff(const matrix3<T>& a, const matrix3<W>& b) {
  return static_cast<T>((a.template cast<W>() - b).cwiseAbs().maxCoeff());
}

}  // namespace

TEMPLATE_TEST_CASE("scaling: the exponent helpers are exact", "[scaling]", float, double) {
  using T = TestType;
  CHECK(detail::safe_square_floor<T> > T(0));
  CHECK(detail::safe_square_ceiling<T> < std::numeric_limits<T>::max());
  // The safe range leaves room for one more product by a component (to_matrix's 2/|q|^2 q_i).
  CHECK(std::isnormal(T(2) / detail::safe_square_ceiling<T>));
  CHECK(std::isfinite(T(2) / detail::safe_square_floor<T>));
  CHECK(detail::unit_exponent(T(0)) == 0);
  CHECK(detail::unit_exponent(std::numeric_limits<T>::infinity()) == 0);
  CHECK(detail::unit_exponent(std::numeric_limits<T>::quiet_NaN()) == 0);
  CHECK(detail::unit_exponent(T(1)) == 1);
  CHECK(detail::unit_exponent(std::numeric_limits<T>::denorm_min()) ==
        std::numeric_limits<T>::min_exponent - std::numeric_limits<T>::digits + 1);
  const vector3<T> v(std::numeric_limits<T>::denorm_min(), T(0),
                     -std::numeric_limits<T>::denorm_min());
  const auto s = detail::rescaled(v);
  CHECK(s.value.x() == T(0.5));
  CHECK(s.value.z() == T(-0.5));
  CHECK(std::ldexp(s.value.x(), s.exponent) == v.x());
  // Everyday input is returned unchanged (bit-identical results there).
  const vector3<T> w(T(1), T(2), T(3));
  CHECK(detail::rescaled(w).exponent == 0);
  CHECK(detail::rescaled(w).value == w);
  CHECK(detail::safe_norm(vector3<T>(std::numeric_limits<T>::max(), T(0), T(0))) ==
        std::numeric_limits<T>::max());
}

TEMPLATE_TEST_CASE("every scale-invariant function works from subnormal to max", "[scaling]", float,
                   double) {
  using T = TestType;
  using W = wide_t<T>;
  const T eps = tolerance<T>();
  const vector3<T> v(T(0.3), T(-0.5), T(0.8));
  for (const quaternion<T>& q : extreme_quaternions<T>()) {
    const quaternion<W> qw = q.template cast<W>();
    INFO("q = (" << q.w << ", " << q.x << ", " << q.y << ", " << q.z << ")");
    const quaternion<W> uw = qw / std::sqrt(squared_norm(qw));

    // norm: relative error, inf only where the true norm exceeds max.
    const W nw = std::sqrt(squared_norm(qw));
    const T n = norm(q);
    if (nw > W(std::numeric_limits<T>::max())) {
      CHECK(std::isinf(n));
    } else {
      // A subnormal norm is exact only to the spacing of subnormals.
      CHECK(std::fabs(W(n) - nw) <= W(eps) * nw + W(std::numeric_limits<T>::denorm_min()));
    }

    // normalized / try_normalized: unit, and the same direction.
    const auto tn = try_normalized(q);
    REQUIRE(tn.has_value());
    const quaternion<T> u = normalized(q);
    CHECK(*tn == u);
    CHECK(std::fabs(squared_norm(u) - T(1)) <= eps);
    CHECK(std::fabs(W(u.w) - uw.w) <= W(eps));
    CHECK(std::fabs(W(u.x) - uw.x) <= W(eps));
    CHECK(std::fabs(W(u.y) - uw.y) <= W(eps));
    CHECK(std::fabs(W(u.z) - uw.z) <= W(eps));

    // rotation_distance / same_rotation: a quaternion is its own rotation at any scale.
    CHECK(rotation_distance(q, q) <= eps);
    CHECK(same_rotation(q, -q));
    CHECK(static_cast<W>(rotation_distance(q, u)) <= W(4 * eps));

    // inverse = q* / |q|^2, relative to its size wherever that is a normal number.
    const quaternion<W> iw = conjugate(qw) / squared_norm(qw);
    const W imax = std::fmax(std::fmax(std::fabs(iw.w), std::fabs(iw.x)),
                             std::fmax(std::fabs(iw.y), std::fabs(iw.z)));
    if (imax < W(std::numeric_limits<T>::max()) / W(4) &&
        imax > W(std::numeric_limits<T>::min()) / W(eps)) {
      const quaternion<T> i = inverse(q);
      const quaternion<W> d = i.template cast<W>() - iw;
      CHECK(static_cast<T>(std::sqrt(squared_norm(d)) / imax) <= T(4) * eps);
    }

    // from_axis_angle with the vector part as the axis, at the same scale.
    if (q.vec().cwiseAbs().maxCoeff() > T(0)) {
      const quaternion<T> fa = from_axis_angle(q.vec(), T(1));
      CHECK(std::fabs(squared_norm(fa) - T(1)) <= eps);
      const vector3<W> axw = qw.vec() / std::sqrt(qw.vec().squaredNorm());
      CHECK(static_cast<T>(
                (fa.vec().template cast<W>() - std::sin(W(0.5)) * axw).cwiseAbs().maxCoeff()) <=
            eps);
    }

    // to_matrix: finite, the rotation of the wide reference.
    const matrix3<T> m = to_matrix(q);
    REQUIRE(m.allFinite());
    CHECK(max_abs_diff(m, to_matrix(qw)) <= eps);

    // rotate / rotate_via_matrix: finite and equal to the reference rotation.
    const vector3<W> vw = v.template cast<W>();
    const vector3<W> rw = rotate(qw, vw);
    CHECK(static_cast<T>((rotate(q, v).template cast<W>() - rw).cwiseAbs().maxCoeff()) <= eps);
    CHECK(static_cast<T>((rotate_via_matrix(q, v).template cast<W>() - rw).cwiseAbs().maxCoeff()) <=
          eps);

    // sandwich = |q|^2 R v: relative to its size, wherever that is a normal number.
    const vector3<W> sw = squared_norm(qw) * rw;
    const W smax = sw.cwiseAbs().maxCoeff();
    const vector3<T> s = sandwich(q, v);
    if (smax < W(std::numeric_limits<T>::max()) / W(4) &&
        smax > W(std::numeric_limits<T>::min()) / W(eps)) {
      CHECK(static_cast<T>((s.template cast<W>() - sw).cwiseAbs().maxCoeff() / smax) <= T(4) * eps);
    } else if (smax >= W(std::numeric_limits<T>::max()) * W(2)) {
      CHECK(!s.allFinite());  // |q|^2 R v is beyond T: the honest answer is inf
    }

    // to_euler: never invalid, never NaN, and the angles reproduce the rotation.
    for (euler_convention c : all_conventions) {
      const euler_result<T> r = to_euler(q, c);
      INFO(to_string(c));
      REQUIRE(r.ok());
      REQUIRE(std::isfinite(r.angles.first));
      REQUIRE(std::isfinite(r.angles.second));
      REQUIRE(std::isfinite(r.angles.third));
      REQUIRE(std::isfinite(r.distance));
      const euler_result<W> rw2 = to_euler(qw, c);
      CHECK(r.status == rw2.status);
      CHECK(rotation_distance(to_quaternion(r.angles, c).template cast<W>(), uw) <= W(T(8) * eps));
    }
  }
}

TEST_CASE("scaling: the issue's reproducers", "[scaling]") {
  using Q = quaterniond;
  // quat2matrix 1.7e308 0 0 1.7e308: a 90 degree turn about z, not NaN.
  const matrix3<double> rz = to_matrix(Q::wxyz(1.7e308, 0, 0, 1.7e308));
  CHECK(rz.allFinite());
  CHECK((rz - to_matrix(Q::wxyz(1, 0, 0, 1))).cwiseAbs().maxCoeff() < 1e-15);
  // (0, 1e200, 0, 0) is the 180 degree turn about x, not the identity.
  CHECK(
      (to_matrix(Q::wxyz(0, 1e200, 0, 0)) - Eigen::Vector3d(1, -1, -1).asDiagonal().toDenseMatrix())
          .cwiseAbs()
          .maxCoeff() == 0.0);
  // (1e-170, 0, 0, 0) is the identity, not NaN; rotate with a tiny q likewise.
  CHECK(to_matrix(Q::wxyz(1e-170, 0, 0, 0)) == matrix3<double>::Identity());
  CHECK(rotate(Q::wxyz(1e-170, 0, 0, 0), Eigen::Vector3d(1, 2, 3)) == Eigen::Vector3d(1, 2, 3));
  CHECK((rotate(Q::wxyz(0, 0, 0, 5e-324), Eigen::Vector3d(1, 2, 3)) - Eigen::Vector3d(-1, -2, 3))
            .norm() < 1e-15);
  // quat2euler --seq ZYX 0 1e-310 0 0: the 180 degree roll, as (0, 1, 0, 0).
  const euler_convention zyx = parse_convention("ZYX").value();
  const auto tiny = to_euler(Q::wxyz(0, 1e-310, 0, 0), zyx);
  const auto unit = to_euler(Q::wxyz(0, 1, 0, 0), zyx);
  CHECK(tiny.status == unit.status);
  CHECK(tiny.angles == unit.angles);
  // norm overflows only when the true norm does.
  CHECK(norm(Q::wxyz(1.7e308, 0, 0, 0)) == 1.7e308);
  CHECK(std::isinf(norm(Q::wxyz(1.7e308, 0, 0, 1.7e308))));
  CHECK(norm(Q::wxyz(0, 0, 5e-324, 0)) == 5e-324);
  CHECK(norm(Q::wxyz(3e-320, 4e-320, 0, 0)) ==
        Approx(5e-320).epsilon(1e-3));  // subnormal: few digits
  // Zero and non-finite quaternions are still refused.
  CHECK_FALSE(try_normalized(Q::wxyz(0, 0, 0, 0)).has_value());
  CHECK_FALSE(
      try_normalized(Q::wxyz(1, std::numeric_limits<double>::infinity(), 0, 0)).has_value());
  CHECK_FALSE(
      try_normalized(Q::wxyz(std::numeric_limits<double>::quiet_NaN(), 1, 0, 0)).has_value());
  CHECK_FALSE(to_euler(Q::wxyz(0, 0, 0, 0), zyx).ok());
  CHECK_FALSE(to_euler(Q::wxyz(1e300, std::numeric_limits<double>::quiet_NaN(), 0, 0), zyx).ok());
}

TEST_CASE("scaling: rotate keeps huge vectors finite unless the result is not", "[scaling]") {
  const quaterniond q = quaterniond::wxyz(1, 0, 0, 1);  // +90 degrees about z
  const Eigen::Vector3d v(1.7e308, 0, 1e-300);
  const Eigen::Vector3d r = rotate(q, v);
  CHECK(r.allFinite());
  CHECK(r.y() == Approx(1.7e308));
  CHECK(std::fabs(r.x()) < 1e293);
  CHECK(rotate(q, Eigen::Vector3d(5e-324, 0, 0)).y() == 5e-324);
}

TEST_CASE("scaling: float rotate is exact-scaled over the whole float range", "[scaling]") {
  // rotate<float> evaluates in double (no rescale): every finite non-zero float q and every
  // finite float v, from the subnormals to FLT_MAX, give the double result of the same inputs
  // rounded once to float (to 1 ulp), finite unless the rotated vector itself overflows.
  auto g = test::make_engine(71);
  std::uniform_real_distribution<double> exponent(-149.0, 127.9);
  std::uniform_real_distribution<double> sign(-1.0, 1.0);
  const auto some = [&] {
    const float m = static_cast<float>(std::exp2(exponent(g)));
    return sign(g) < 0 ? -m : m;
  };
  for (int i = 0; i < 20000; ++i) {
    const float qs = static_cast<float>(std::exp2(exponent(g)));
    const quaternion<float> u = test::random_unit_quaternion<float>(g);
    const quaternion<float> q = quaternion<float>::wxyz(u.w * qs, u.x * qs, u.y * qs, u.z * qs);
    const quaternion<double> qd =
        quaternion<double>::wxyz(static_cast<double>(q.w), static_cast<double>(q.x),
                                 static_cast<double>(q.y), static_cast<double>(q.z));
    if (squared_norm(qd) == 0.0) {
      continue;  // the product underflowed to zero: not a rotation
    }
    const Eigen::Vector3f v(some(), i % 3 == 0 ? 0.0F : some(), some());
    const Eigen::Vector3f r = rotate(q, v);
    const Eigen::Vector3d rd = rotate(qd, v.cast<double>());
    INFO("q " << q.w << ' ' << q.x << ' ' << q.y << ' ' << q.z << " v " << v.transpose());
    bool overflows = false;
    for (int k = 0; k < 3; ++k) {
      const double want = rd[k];
      if (std::fabs(want) >= static_cast<double>(std::numeric_limits<float>::max())) {
        overflows = true;  // the rotated component itself overflows float
        continue;
      }
      const float lo =
          std::nextafter(static_cast<float>(want), -std::numeric_limits<float>::infinity());
      const float hi =
          std::nextafter(static_cast<float>(want), std::numeric_limits<float>::infinity());
      CHECK(std::isfinite(r[k]));
      CHECK(r[k] >= lo);
      CHECK(r[k] <= hi);
    }
    if (!overflows) {
      CHECK(std::fabs(r.cast<double>().norm() - v.cast<double>().norm()) <=
            4e-7 * v.cast<double>().norm() + 1e-44);
    }
  }
  // The extremes by hand: a subnormal q, a vector at FLT_MAX, the smallest subnormal vector.
  const quaternion<float> tiny = quaternion<float>::wxyz(0, 0, 0, 1e-45F);  // 180 deg about z
  CHECK(rotate(tiny, Eigen::Vector3f(1, 2, 3)) == Eigen::Vector3f(-1, -2, 3));
  const quaternion<float> z90 = quaternion<float>::wxyz(1e38F, 0, 0, 1e38F);
  const Eigen::Vector3f big = rotate(z90, Eigen::Vector3f(3.4e38F, 0, 1e-45F));
  CHECK(big.allFinite());
  CHECK(big.y() == Approx(3.4e38F));
  CHECK(rotate(z90, Eigen::Vector3f(1e-45F, 0, 0)).y() == 1e-45F);
}
