/// @file quaternion.hpp
/// quaternion<T>: Hamilton, scalar-first, active. The algebra of Perumal 2011, Sec. 5.
///
/// Conventions (written once here, copied to the README, pinned in
/// tests/core/conventions_block_test.cpp):
///  1. Hamilton algebra: i^2 = j^2 = k^2 = ijk = -1, so ij = k (Perumal 2011, Eq. 23).
///     JPL quaternions (ij = -k) are not the native convention; interop/jpl.hpp converts them.
///  2. Scalar first everywhere: memory, factories, printing and the CLI use (w, x, y, z),
///     the paper's Q = [q0, q]^T = (q0, q1, q2, q3). Factories are named (`wxyz`, `xyzw`)
///     so the order is visible at every call site.
///  3. Active rotation: v' = q v q* (Eq. 19), matrix R(q) of Eq. 25/30. `p * q` applies q
///     first, then p. Name frames in variables: `q_inertial_from_body`.
///  4. Euler angles: 12 sequences x {intrinsic, extrinsic}; see euler_angles.hpp.
///  5. Double cover: q and -q are the same rotation. Conversions return the w >= 0 form;
///     `same_rotation` compares rotations, not components.
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <cmath>
#include <limits>
#include <optional>
#include <quatregion/concepts.hpp>
#include <quatregion/config.hpp>
#include <quatregion/constants.hpp>
#include <quatregion/scaling.hpp>
#include <quatregion/types.hpp>
#include <span>
#include <type_traits>

namespace quatregion {

/// A Hamilton quaternion w + x i + y j + z k, stored scalar first.
/// @note Perumal 2011, Eq. 12-14: the paper's Q = [q0, q]^T with q0 = w, q = (x, y, z).
/// Not necessarily unit: functions that need a rotation say so, and most (rotate, to_euler,
/// to_matrix) are norm-invariant. The default value is the identity rotation.
template <real_scalar T>
class quaternion {
 public:
  using scalar_type = T;
  using vector3 = ::quatregion::vector3<T>;

  T w{1};  ///< scalar part q0
  T x{0};  ///< i component q1
  T y{0};  ///< j component q2
  T z{0};  ///< k component q3

  /// The identity rotation 1 + 0i + 0j + 0k.
  constexpr quaternion() noexcept = default;

  /// From components in scalar-first order (w, x, y, z): the paper's [q0, q1, q2, q3].
  [[nodiscard]] static constexpr quaternion wxyz(T w, T x, T y, T z) noexcept {
    return quaternion(w, x, y, z);
  }
  /// From components in scalar-last order (x, y, z, w): scipy's default, Eigen's coeffs(),
  /// ROS messages.
  [[nodiscard]] static constexpr quaternion xyzw(T x, T y, T z, T w) noexcept {
    return quaternion(w, x, y, z);
  }
  /// From a scalar part and a vector part.
  [[nodiscard]] static constexpr quaternion from_scalar_vector(T w, const vector3& v) noexcept {
    return quaternion(w, v.x(), v.y(), v.z());
  }
  /// The identity rotation.
  [[nodiscard]] static constexpr quaternion identity() noexcept { return quaternion(); }
  /// Pure quaternion [0, v] (Eq. 13): how a vector enters the sandwich of Eq. 19.
  [[nodiscard]] static constexpr quaternion pure(const vector3& v) noexcept {
    return quaternion(T(0), v.x(), v.y(), v.z());
  }
  /// Real quaternion [s, 0] (Eq. 14).
  [[nodiscard]] static constexpr quaternion real(T s) noexcept {
    return quaternion(s, T(0), T(0), T(0));
  }

  /// Scalar part q0.
  [[nodiscard]] constexpr T scalar() const noexcept { return w; }
  /// Vector part q = (q1, q2, q3).
  [[nodiscard]] vector3 vec() const noexcept { return vector3(x, y, z); }

  /// Component i in scalar-first order: 0 -> w, 1 -> x, 2 -> y, 3 -> z.
  [[nodiscard]] constexpr T operator[](int i) const noexcept {
    return i == 0 ? w : i == 1 ? x : i == 2 ? y : z;
  }

  /// Converts the scalar type.
  template <real_scalar U>
  [[nodiscard]] constexpr quaternion<U> cast() const noexcept {
    return quaternion<U>::wxyz(static_cast<U>(w), static_cast<U>(x), static_cast<U>(y),
                               static_cast<U>(z));
  }

  /// Exact component-wise equality (q and -q compare unequal: use same_rotation).
  [[nodiscard]] friend constexpr bool operator==(const quaternion&,
                                                 const quaternion&) noexcept = default;

 private:
  constexpr quaternion(T w_, T x_, T y_, T z_) noexcept : w(w_), x(x_), y(y_), z(z_) {}
};

using quaternionf = quaternion<float>;
using quaterniond = quaternion<double>;
using quaternionl = quaternion<long double>;

// --- algebra (constexpr: arithmetic only) -------------------------------------------------

/// Hamilton product by the rules of Eq. 23 (ij = k, jk = i, ki = j, i^2 = j^2 = k^2 = -1).
/// As rotations, (p * q) applies q first, then p.
template <real_scalar T>
[[nodiscard]] constexpr quaternion<T> operator*(const quaternion<T>& p,
                                                const quaternion<T>& q) noexcept {
  return quaternion<T>::wxyz(
      p.w * q.w - p.x * q.x - p.y * q.y - p.z * q.z, p.w * q.x + p.x * q.w + p.y * q.z - p.z * q.y,
      p.w * q.y - p.x * q.z + p.y * q.w + p.z * q.x, p.w * q.z + p.x * q.y - p.y * q.x + p.z * q.w);
}

template <real_scalar T>
[[nodiscard]] constexpr quaternion<T> operator+(const quaternion<T>& p,
                                                const quaternion<T>& q) noexcept {
  return quaternion<T>::wxyz(p.w + q.w, p.x + q.x, p.y + q.y, p.z + q.z);
}

template <real_scalar T>
[[nodiscard]] constexpr quaternion<T> operator-(const quaternion<T>& p,
                                                const quaternion<T>& q) noexcept {
  return quaternion<T>::wxyz(p.w - q.w, p.x - q.x, p.y - q.y, p.z - q.z);
}

template <real_scalar T>
[[nodiscard]] constexpr quaternion<T> operator-(const quaternion<T>& q) noexcept {
  return quaternion<T>::wxyz(-q.w, -q.x, -q.y, -q.z);
}

template <real_scalar T>
[[nodiscard]] constexpr quaternion<T> operator*(T s, const quaternion<T>& q) noexcept {
  return quaternion<T>::wxyz(s * q.w, s * q.x, s * q.y, s * q.z);
}

template <real_scalar T>
[[nodiscard]] constexpr quaternion<T> operator*(const quaternion<T>& q, T s) noexcept {
  return s * q;
}

template <real_scalar T>
[[nodiscard]] constexpr quaternion<T> operator/(const quaternion<T>& q, T s) noexcept {
  return quaternion<T>::wxyz(q.w / s, q.x / s, q.y / s, q.z / s);
}

/// Conjugate Q* = [q0, -q] (Eq. 18's sign pattern; for a unit quaternion it is the inverse).
template <real_scalar T>
[[nodiscard]] constexpr quaternion<T> conjugate(const quaternion<T>& q) noexcept {
  return quaternion<T>::wxyz(q.w, -q.x, -q.y, -q.z);
}

/// Four-dimensional dot product p . q.
template <real_scalar T>
[[nodiscard]] constexpr T dot(const quaternion<T>& p, const quaternion<T>& q) noexcept {
  return p.w * q.w + p.x * q.x + p.y * q.y + p.z * q.z;
}

/// |Q|^2 = q0^2 + q1^2 + q2^2 + q3^2 (Eq. 15 squared).
template <real_scalar T>
[[nodiscard]] constexpr T squared_norm(const quaternion<T>& q) noexcept {
  return dot(q, q);
}

/// True if every component is finite.
template <real_scalar T>
[[nodiscard]] inline bool is_finite(const quaternion<T>& q) noexcept {
  return std::isfinite(q.w) && std::isfinite(q.x) && std::isfinite(q.y) && std::isfinite(q.z);
}

/// True if |w| <= tol * |q| (Eq. 13, within a tolerance).
template <real_scalar T>
[[nodiscard]] constexpr bool is_pure(const quaternion<T>& q, T tol = T(0)) noexcept {
  const T bound = tol * tol * squared_norm(q);
  return q.w * q.w <= bound;
}

/// True if the vector part vanishes within tol * |q| (Eq. 14).
template <real_scalar T>
[[nodiscard]] constexpr bool is_real(const quaternion<T>& q, T tol = T(0)) noexcept {
  const T bound = tol * tol * squared_norm(q);
  return q.x * q.x + q.y * q.y + q.z * q.z <= bound;
}

// --- norms and normalisation --------------------------------------------------------------

namespace detail {

/// A quaternion scaled by 2^-exponent, exactly (see scaling.hpp).
template <real_scalar T>
struct rescaled_quaternion {
  quaternion<T> value;
  int exponent{0};
};

/// q unchanged (exponent 0) when |q|^2 is in the safe range; otherwise q 2^-e with the largest
/// |component| in [0.5, 1) (component-wise ldexp: exact, also from subnormals, where the single
/// factor 2^-e would overflow). Zero or non-finite q is returned unchanged with exponent 0.
/// The one rescale behind every norm-invariant function of the core and the batch fallback.
template <real_scalar T>
[[nodiscard]] inline rescaled_quaternion<T> rescaled(const quaternion<T>& q) noexcept {
  if (squares_in_safe_range(squared_norm(q))) {
    return {q, 0};
  }
  const T m = std::fmax(std::fmax(std::fabs(q.w), std::fabs(q.x)),
                        std::fmax(std::fabs(q.y), std::fabs(q.z)));
  const int e = unit_exponent(m);
  if (e == 0 || !is_finite(q)) {
    return {q, 0};
  }
  return {quaternion<T>::wxyz(std::ldexp(q.w, -e), std::ldexp(q.x, -e), std::ldexp(q.y, -e),
                              std::ldexp(q.z, -e)),
          e};
}

}  // namespace detail

/// |Q| (Eq. 15), computed without overflow or underflow for any finite input (inf only when
/// the true norm exceeds the largest finite T, e.g. four components of 1.7e308).
template <real_scalar T>
[[nodiscard]] inline T norm(const quaternion<T>& q) noexcept {
  const detail::rescaled_quaternion<T> s = detail::rescaled(q);
  return std::ldexp(std::sqrt(squared_norm(s.value)), s.exponent);
}

/// Q / |Q| (Eq. 29), or nullopt for the zero or a non-finite quaternion. Any finite non-zero
/// scale works, from subnormal components to the largest T (the division is by the norm of
/// the exactly rescaled q, which never overflows).
template <real_scalar T>
[[nodiscard]] inline std::optional<quaternion<T>> try_normalized(const quaternion<T>& q) noexcept {
  if (!is_finite(q)) {
    return std::nullopt;
  }
  const quaternion<T> s = detail::rescaled(q).value;
  const T n = std::sqrt(squared_norm(s));
  if (!(n > T(0))) {
    return std::nullopt;
  }
  return s / n;
}

/// Q / |Q| (Eq. 29), for any finite non-zero scale (see try_normalized).
/// @pre q is finite and non-zero (asserted in debug builds; use try_normalized otherwise).
template <real_scalar T>
[[nodiscard]] inline quaternion<T> normalized(const quaternion<T>& q) noexcept {
  const quaternion<T> s = detail::rescaled(q).value;
  const T n = std::sqrt(squared_norm(s));
  QUATREGION_ASSERT(n > T(0) && std::isfinite(n), "normalized: zero or non-finite quaternion");
  return s / n;
}

/// Multiplicative inverse Q* / |Q|^2; for a unit quaternion this is the conjugate. Computed
/// on the exactly rescaled q, so it overflows or underflows only where 1/|Q| itself does.
/// @pre q is non-zero.
template <real_scalar T>
[[nodiscard]] inline quaternion<T> inverse(const quaternion<T>& q) noexcept {
  const detail::rescaled_quaternion<T> s = detail::rescaled(q);
  const T n2 = squared_norm(s.value);
  QUATREGION_ASSERT(n2 > T(0), "inverse: zero quaternion");
  const quaternion<T> r = conjugate(s.value) / n2;
  if (s.exponent == 0) {
    return r;
  }
  return quaternion<T>::wxyz(std::ldexp(r.w, -s.exponent), std::ldexp(r.x, -s.exponent),
                             std::ldexp(r.y, -s.exponent), std::ldexp(r.z, -s.exponent));
}

// --- sign conventions (double cover) ------------------------------------------------------

/// The representative of the rotation with w > 0; when w == 0, the first non-zero of
/// (x, y, z) is made positive. q and canonical(q) are the same rotation.
template <real_scalar T>
[[nodiscard]] constexpr quaternion<T> canonical(const quaternion<T>& q) noexcept {
  bool flip = false;
  if (q.w != T(0)) {
    flip = q.w < T(0);
  } else if (q.x != T(0)) {
    flip = q.x < T(0);
  } else if (q.y != T(0)) {
    flip = q.y < T(0);
  } else {
    flip = q.z < T(0);
  }
  return flip ? -q : q;
}

/// q or -q, whichever is closer to `previous` (dot >= 0): keeps a time series of
/// attitudes free of sign flips, which interpolation and filtering need.
template <real_scalar T>
[[nodiscard]] constexpr quaternion<T> continuous_with(const quaternion<T>& q,
                                                      const quaternion<T>& previous) noexcept {
  return dot(q, previous) < T(0) ? -q : q;
}

/// Makes a whole series sign-continuous in place (each element continuous with the one before).
template <real_scalar T>
constexpr void make_continuous(std::span<quaternion<T>> series) noexcept {
  for (std::size_t i = 1; i < series.size(); ++i) {
    series[i] = continuous_with(series[i], series[i - 1]);
  }
}

// --- rotations ----------------------------------------------------------------------------

/// Rotation angle, in [0, pi], between the rotations p and q (the angle of p^-1 q).
/// Respects the double cover and is accurate for tiny angles (atan2, not acos).
/// @pre p and q are non-zero and finite.
template <real_scalar T>
[[nodiscard]] inline T rotation_distance(const quaternion<T>& p, const quaternion<T>& q) noexcept {
  // Both rescaled exactly first, so the product neither overflows nor underflows.
  const quaternion<T> d = conjugate(detail::rescaled(p).value) * detail::rescaled(q).value;
  const T v = std::hypot(std::hypot(d.x, d.y), d.z);
  return T(2) * std::atan2(v, std::fabs(d.w));
}

/// True if p and q represent the same rotation within `tol` radians (q and -q are equal).
template <real_scalar T>
[[nodiscard]] inline bool same_rotation(const quaternion<T>& p, const quaternion<T>& q,
                                        T tol = T(64) *
                                                std::numeric_limits<T>::epsilon()) noexcept {
  return rotation_distance(p, q) <= tol;
}

/// Angle-axis pair. `axis` is unit; `angle` in [0, pi] when produced by to_axis_angle.
template <real_scalar T>
struct axis_angle {
  vector3<T> axis{T(1), T(0), T(0)};
  T angle{0};
};

/// Q = cos(theta/2) + sin(theta/2) n for any axis direction n (normalised here).
/// @note Generalises Eq. 16, which restricts n to i, j or k. A zero axis gives the identity.
template <real_scalar T>
[[nodiscard]] inline quaternion<T> from_axis_angle(const vector3<T>& axis_in, T angle) noexcept {
  const vector3<T> axis = detail::rescaled(axis_in).value;  // any finite non-zero length
  const T n = axis.norm();
  if (!(n > T(0))) {
    return quaternion<T>::identity();
  }
  const T s = std::sin(angle / T(2)) / n;
  return quaternion<T>::wxyz(std::cos(angle / T(2)), s * axis.x(), s * axis.y(), s * axis.z());
}

/// The rotation's unit axis and angle in [0, pi]; the identity gives axis (1, 0, 0), angle 0.
/// Norm-invariant; uses atan2 so small angles keep full precision.
/// @pre q is non-zero and finite.
template <real_scalar T>
[[nodiscard]] inline axis_angle<T> to_axis_angle(const quaternion<T>& q) noexcept {
  const quaternion<T> c = canonical(q);
  const T v = std::hypot(std::hypot(c.x, c.y), c.z);
  axis_angle<T> out;
  if (v > T(0)) {
    out.axis = vector3<T>(c.x / v, c.y / v, c.z / v);
    out.angle = T(2) * std::atan2(v, c.w);
  }
  return out;
}

/// Single-axis quaternions Q_x, Q_y, Q_z (Eqs. 20-22), axis index 0, 1, 2.
template <real_scalar T>
[[nodiscard]] inline quaternion<T> elementary_quaternion(int axis_index, T angle) noexcept {
  const T c = std::cos(angle / T(2));
  const T s = std::sin(angle / T(2));
  return quaternion<T>::wxyz(c, axis_index == 0 ? s : T(0), axis_index == 1 ? s : T(0),
                             axis_index == 2 ? s : T(0));
}

/// Q_x(alpha) = cos(alpha/2) + sin(alpha/2) i (Eq. 20).
template <real_scalar T>
[[nodiscard]] inline quaternion<T> quat_x(T alpha) noexcept {
  return elementary_quaternion(0, alpha);
}
/// Q_y(beta) = cos(beta/2) + sin(beta/2) j (Eq. 21).
template <real_scalar T>
[[nodiscard]] inline quaternion<T> quat_y(T beta) noexcept {
  return elementary_quaternion(1, beta);
}
/// Q_z(gamma) = cos(gamma/2) + sin(gamma/2) k (Eq. 22).
template <real_scalar T>
[[nodiscard]] inline quaternion<T> quat_z(T gamma) noexcept {
  return elementary_quaternion(2, gamma);
}

/// Active rotation of v by q: q v q^-1 (Eq. 19 made norm-invariant). For unit q this equals
/// the sandwich q v q* and the matrix product R(q) v of Eq. 30. Any finite non-zero scale of
/// q works (q is rescaled exactly first, and v too; float evaluates in double instead, where
/// no rescale is needed), so the result overflows only when the rotated vector itself does.
/// @pre q is non-zero and finite.
/// T comes from q alone, so any Eigen 3-vector expression converts (`rotate(q, V.col(i))`).
template <real_scalar T>
[[nodiscard]] QUATREGION_FORCE_INLINE inline vector3<T> rotate(
    const quaternion<T>& q_in, const std::type_identity_t<vector3<T>>& v_in) noexcept {
  if constexpr (std::is_same_v<T, float>) {
    // float: the same formula in double, which needs no rescale at all. Every finite
    // non-zero float has |x| in [2^-149, 2^128), so |q|^2 is in [2^-298, 2^258], s in
    // [2^-257, 2^299], |t| <= 2 |v| / |q| <= 2^278, and every non-zero intermediate stays
    // between about 2^-710 and 2^280: inside the normal doubles. The one rounding to float at
    // the end is then the only one a float result can see (the double evaluation is ~2^-50
    // relative); a rotated component beyond FLT_MAX becomes inf, as it must. Branch-free and
    // without the exponent arithmetic, a caller's loop vectorises (when q is loop-invariant,
    // s is hoisted out of it).
    const double w = static_cast<double>(q_in.w), x = static_cast<double>(q_in.x),
                 y = static_cast<double>(q_in.y), z = static_cast<double>(q_in.z);
    const double vx = static_cast<double>(v_in.x()), vy = static_cast<double>(v_in.y()),
                 vz = static_cast<double>(v_in.z());
    const double s = 2.0 / (w * w + x * x + y * y + z * z);
    const double tx = s * (y * vz - z * vy);
    const double ty = s * (z * vx - x * vz);
    const double tz = s * (x * vy - y * vx);
    return vector3<T>(static_cast<float>(vx + w * tx + (y * tz - z * ty)),
                      static_cast<float>(vy + w * ty + (z * tx - x * tz)),
                      static_cast<float>(vz + w * tz + (x * ty - y * tx)));
  } else {
    // v' = v + 2w (u x v) + 2 u x (u x v), divided through by |q|^2 for non-unit q. Spelled
    // out per component (the same operations in the same order as the vector expression).
    // The exact rescales of q and v (detail::rescaled: 2^-e from the largest component when the
    // squares leave the safe range, e = 0 otherwise) are written branch-free here: exponents
    // from the bits and power-of-two factors (ldexp_factors, the results of std::ldexp), so in
    // the well-scaled case every factor is 1 and a loop of rotate() vectorises
    // (docs/benchmarks.md); 1e-310 or 1e308 inputs get the same bits as before.
    const auto amax = [](T a, T b) { return a > b ? a : b; };
    const T qm = amax(amax(std::fabs(q_in.w), std::fabs(q_in.x)),
                      amax(std::fabs(q_in.y), std::fabs(q_in.z)));
    const int eq =
        detail::squares_in_safe_range(squared_norm(q_in)) ? 0 : detail::unit_exponent_bits(qm);
    const detail::pow2_factors<T> fq = detail::ldexp_factors<T>(-eq);
    const quaternion<T> q = quaternion<T>::wxyz(q_in.w * fq.a * fq.b, q_in.x * fq.a * fq.b,
                                                q_in.y * fq.a * fq.b, q_in.z * fq.a * fq.b);
    const T vx0 = v_in.x(), vy0 = v_in.y(), vz0 = v_in.z();
    const T vm = amax(amax(std::fabs(vx0), std::fabs(vy0)), std::fabs(vz0));
    const int ev = detail::squares_in_safe_range(vx0 * vx0 + vy0 * vy0 + vz0 * vz0)
                       ? 0
                       : detail::unit_exponent_bits(vm);
    const detail::pow2_factors<T> fv = detail::ldexp_factors<T>(-ev);
    const T vx = vx0 * fv.a * fv.b, vy = vy0 * fv.a * fv.b, vz = vz0 * fv.a * fv.b;
    const T n2 = squared_norm(q);
    const T s = T(2) / n2;
    const T tx = s * (q.y * vz - q.z * vy);
    const T ty = s * (q.z * vx - q.x * vz);
    const T tz = s * (q.x * vy - q.y * vx);
    const detail::pow2_factors<T> back = detail::ldexp_factors<T>(ev);
    return vector3<T>((vx + q.w * tx + (q.y * tz - q.z * ty)) * back.a * back.b,
                      (vy + q.w * ty + (q.z * tx - q.x * tz)) * back.a * back.b,
                      (vz + q.w * tz + (q.x * ty - q.y * tx)) * back.a * back.b);
  }
}

/// The literal sandwich Q t Q* (Eq. 19 with t as the pure quaternion of Eq. 13): the vector
/// part of the product. For a non-unit Q the result is scaled by |Q|^2: it is |Q|^2 R(Q) t,
/// computed as the literal product when Q and t are in the everyday range, and otherwise as
/// rotate(Q, t) times |Q|^2 applied through the exponents (so it overflows or underflows only
/// where |Q|^2 R t itself does).
template <real_scalar T>
[[nodiscard]] inline vector3<T> sandwich(const quaternion<T>& q,
                                         const std::type_identity_t<vector3<T>>& v) noexcept {
  const detail::rescaled_quaternion<T> qs = detail::rescaled(q);
  if (qs.exponent == 0 && detail::squares_in_safe_range(v.squaredNorm())) {
    const quaternion<T> r = q * quaternion<T>::pure(v) * conjugate(q);
    return r.vec();
  }
  const vector3<T> r = rotate(qs.value, v) * squared_norm(qs.value);
  const int e = 2 * qs.exponent;
  return vector3<T>(std::ldexp(r.x(), e), std::ldexp(r.y(), e), std::ldexp(r.z(), e));
}

// --- exponential and logarithm ------------------------------------------------------------

/// exp(q) = e^w (cos|v| + sin|v| v/|v|); for a pure quaternion (0, theta/2 n) this is the
/// unit quaternion of the rotation by theta about n.
template <real_scalar T>
[[nodiscard]] inline quaternion<T> exp(const quaternion<T>& q) noexcept {
  const T th = std::hypot(std::hypot(q.x, q.y), q.z);
  const T ew = std::exp(q.w);
  // sin(th)/th without cancellation: for th below ~eps^(1/4), 1 - th^2/6 is exact to rounding.
  const T sinc = th < std::sqrt(std::sqrt(std::numeric_limits<T>::epsilon()))
                     ? T(1) - th * th / T(6)
                     : std::sin(th) / th;
  const T k = ew * sinc;
  return quaternion<T>::wxyz(ew * std::cos(th), k * q.x, k * q.y, k * q.z);
}

/// log(q) = (ln|q|, atan2(|v|, w) v/|v|), the principal logarithm (vector part length in [0, pi]).
/// @pre q is non-zero.
template <real_scalar T>
[[nodiscard]] inline quaternion<T> log(const quaternion<T>& q) noexcept {
  const T v = std::hypot(std::hypot(q.x, q.y), q.z);
  const T n = norm(q);
  const T th = std::atan2(v, q.w);
  // th / v -> 1/|q| as v -> 0 (the atan2 form keeps precision for tiny rotations).
  const T k = v > T(0) ? th / v : T(1) / n;
  return quaternion<T>::wxyz(std::log(n), k * q.x, k * q.y, k * q.z);
}

/// Rotation vector theta n (axis times angle, |.| in [0, pi]) of a rotation.
template <real_scalar T>
[[nodiscard]] inline vector3<T> to_rotation_vector(const quaternion<T>& q) noexcept {
  const quaternion<T> c = canonical(q);
  const quaternion<T> l = log(c);
  return T(2) * l.vec();
}

/// Unit quaternion of the rotation vector r = theta n: exp((0, r/2)).
template <real_scalar T>
[[nodiscard]] inline quaternion<T> from_rotation_vector(const vector3<T>& r) noexcept {
  return exp(quaternion<T>::pure(r / T(2)));
}

namespace detail {
template <class D>
concept eigen_vector3_expression = requires {
  typename D::Scalar;
  requires D::RowsAtCompileTime == 3 && D::ColsAtCompileTime == 1;
}
&&real_scalar<typename D::Scalar>;
}  // namespace detail

/// from_rotation_vector of any Eigen 3-vector expression (`from_rotation_vector(V.col(i))`).
template <class D>
requires detail::eigen_vector3_expression<D>
[[nodiscard]] inline quaternion<typename D::Scalar> from_rotation_vector(
    const Eigen::MatrixBase<D>& r) noexcept {
  return from_rotation_vector(vector3<typename D::Scalar>(r));
}
/// from_axis_angle of any Eigen 3-vector expression as the axis.
template <class D>
requires detail::eigen_vector3_expression<D>
[[nodiscard]] inline quaternion<typename D::Scalar> from_axis_angle(
    const Eigen::MatrixBase<D>& axis, typename D::Scalar angle) noexcept {
  return from_axis_angle(vector3<typename D::Scalar>(axis), angle);
}

// --- interpolation ------------------------------------------------------------------------

/// Normalised linear interpolation along the shorter arc; t in [0, 1].
/// @pre p and q are unit.
template <real_scalar T>
[[nodiscard]] inline quaternion<T> nlerp(const quaternion<T>& p, const quaternion<T>& q,
                                         T t) noexcept {
  const quaternion<T> qq = dot(p, q) < T(0) ? -q : q;
  return normalized((T(1) - t) * p + t * qq);
}

/// Spherical linear interpolation along the shorter arc (constant angular rate); t in [0, 1].
/// The arc angle comes from atan2(|p - q|, |p + q|), so no acos can return NaN when
/// rounding pushes p.q past 1.
/// @pre p and q are unit.
template <real_scalar T>
[[nodiscard]] inline quaternion<T> slerp(const quaternion<T>& p, const quaternion<T>& q,
                                         T t) noexcept {
  const quaternion<T> qq = dot(p, q) < T(0) ? -q : q;
  const T omega = T(2) * std::atan2(norm(p - qq), norm(p + qq));  // angle between p and qq
  if (omega < std::sqrt(std::numeric_limits<T>::epsilon())) {
    return nlerp(p, qq, t);
  }
  const T s = std::sin(omega);
  const T a = std::sin((T(1) - t) * omega) / s;
  const T b = std::sin(t * omega) / s;
  return a * p + b * qq;
}

// --- Eigen interoperation -----------------------------------------------------------------

/// To Eigen::Quaternion (whose constructor is w-first but whose coeffs() are x, y, z, w).
template <real_scalar T>
[[nodiscard]] inline Eigen::Quaternion<T> to_eigen(const quaternion<T>& q) noexcept {
  return Eigen::Quaternion<T>(q.w, q.x, q.y, q.z);
}

/// From Eigen::Quaternion, reading its components by name (never by storage order).
template <real_scalar T>
[[nodiscard]] inline quaternion<T> from_eigen(const Eigen::Quaternion<T>& q) noexcept {
  return quaternion<T>::wxyz(q.w(), q.x(), q.y(), q.z());
}

}  // namespace quatregion
