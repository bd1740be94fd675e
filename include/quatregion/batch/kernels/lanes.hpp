/// @file batch/kernels/lanes.hpp
/// The conversions as lane algorithms (one register of records at a time, no branches): the
/// Bernardes-Viollet direct method for quaternion -> Euler, sincos products for Euler ->
/// quaternion, Shepperd/Markley for matrices.
/// SIMD kernels of the batch conversions, templated on the xsimd architecture (see
/// batch/kernels.hpp for why every function has the architecture among its parameters).
/// IWYU pragma: private, include <quatregion/batch.hpp>
#pragma once

#include <quatregion/batch/common.hpp>
#include <quatregion/batch/kernels/math.hpp>
#include <utility>

namespace quatregion::detail::simd {

template <class T, class A>
struct euler_lanes {
  vec<T, A> e1, e2, e3, dist;
  mask<T, A> singular, near;
};

/// What the first stage of quat_to_euler leaves for the middle angle and the outer ones.
template <class T, class A>
struct euler_stage1 {
  vec<T, A> root, hi;                      // the middle angle's atan_ratio operands
  vec<T, A> y_diff, x_diff, y_sum, x_sum;  // arg((a + ib)(c -/+ id)), regular lanes
  vec<T, A> y_sq, x_sq;                    // arg((u + iv)^2), singular lanes
  mask<T, A> near_zero;                    // theta <= pi/2
};
/// What the second stage leaves for the outer angles.
template <class T, class A>
struct euler_stage2 {
  vec<T, A> dist, theta, y1, x1, y3, x3;
  mask<T, A> singular;
};

/// Bernardes-Viollet direct method on one register of quaternions: the algorithm of
/// detail::euler_from_quaternion with the singular branch as selects, rearranged to need three
/// divisions and one square root per lane (no per-lane branch, no call):
///  - with H = a^2 + b^2, L = c^2 + d^2: dist = 2 atan(sqrt(L H) / max(L, H));
///  - half_sum -/+ half_diff = arg((a + ib)(c -/+ id)), and at the singularity 2 half_sum =
///    arg((a + ib)^2), 2 half_diff = arg((c + id)^2): each outer angle is one atan2 of
///    products selected per lane, so the two outer angles cost two atan2 in all.
/// The angles equal the scalar ones modulo 2 pi up to rounding (a few ulp). Lanes whose squared
/// norm is outside [norm_floor, norm_ceiling] are reported in `abnormal`.
/// In three stages: euler_stage_products (here), euler_stage_middle and euler_stage_outer,
/// which quat_to_euler below composes and the chunked loop of quat2euler (spans.hpp) runs over
/// several registers one stage at a time.
template <class T, class A>
[[nodiscard]] QUATREGION_BATCH_ALWAYS_INLINE euler_stage1<T, A> euler_stage_products(
    const vec<T, A>& w, const vec<T, A> (&v)[3], const euler_plan& p,
    mask<T, A>& abnormal) noexcept {
  using V = vec<T, A>;
  const V n2 = xsimd::fma(w, w, xsimd::fma(v[0], v[0], xsimd::fma(v[1], v[1], v[2] * v[2])));
  abnormal = non_finite_bits<T, A>(n2) | (n2 < V(norm_floor<T>)) | (n2 > V(norm_ceiling<T>));
  V a, b, c, d;
  if (p.symmetric) {
    a = w;
    b = v[p.i];
    c = v[p.j];
    d = with_sign<T, A>(v[p.k], p.sign);
  } else {
    // Tait-Bryan: the symmetric form after a 45 degree change of variables.
    const V vk = with_sign<T, A>(v[p.k], p.sign);
    a = w - v[p.j];
    b = v[p.i] + vk;
    c = v[p.j] + w;
    d = vk - v[p.i];
  }
  // Both products rounded, then one add (no fma): xsimd 8.1 has no AVX-512 fma kernel and
  // computed fma(a, a, b * b) as a * a + b * b, which GCC contracted as it liked, not always
  // alike for hh and ll. Rounded alike, every level (scalar, SSE2, AVX2, AVX-512, the
  // WebAssembly build) gets the same two sums, and hh == ll exactly when (a, b) and (c, d)
  // are equal up to signs (a pure yaw of any scale: middle angle exactly 0).
  const V hh = rounded(a * a) + rounded(b * b);
  const V ll = rounded(c * c) + rounded(d * d);
  euler_stage1<T, A> r;
  r.near_zero = ll <= hh;  // theta <= pi/2
  // dist = 2 atan(sqrt(min/max)) = 2 atan(sqrt(L H) / max): the distance to the nearer
  // singular value with full relative precision; theta from it without cancellation.
  r.hi = xsimd::select(r.near_zero, hh, ll);
  r.root = xsimd::sqrt(ll * hh);
  // arg((a + ib)(c - id)) = half_sum - half_diff, arg((a + ib)(c + id)) = half_sum + half_diff.
  // All four products are rounded alike (no fused multiply-add here), so symmetric inputs
  // cancel exactly as in the scalar path: a pure yaw gives a third angle of exactly 0, not a
  // 1e-17 residue. rounded() stops the compiler from contracting them into FMAs.
  const V ad = rounded(a * d);
  const V bd = rounded(b * d);
  const V bc = rounded(b * c);
  const V ac = rounded(a * c);
  r.y_diff = bc - ad;
  r.x_diff = ac + bd;
  r.y_sum = bc + ad;
  r.x_sum = ac - bd;
  // At the singularity, twice one half angle: arg((u + iv)^2), (u, v) = (a, b) or (c, d).
  const V u = xsimd::select(r.near_zero, a, c);
  const V vv = xsimd::select(r.near_zero, b, d);
  r.y_sq = u * vv;
  r.x_sq = (u - vv) * (u + vv);
  return r;
}

/// Stage 2: the middle angle, the singular lanes and the outer angles' atan2 operands.
template <class T, class A>
[[nodiscard]] QUATREGION_BATCH_ALWAYS_INLINE euler_stage2<T, A> euler_stage_middle(
    const euler_stage1<T, A>& s, const euler_plan& p, T singular_threshold) noexcept {
  using V = vec<T, A>;
  using K = atan_constants<T>;
  euler_stage2<T, A> r;
  const V half = atan_ratio<T, A>(s.root, s.hi);
  r.dist = half + half;
  r.theta = xsimd::select(s.near_zero, r.dist, V(K::pi_hi) - (r.dist - V(K::pi_lo)));
  r.singular = r.dist <= V(singular_threshold);
  const V zero(T(0));
  const V one(T(1));
  if (p.intrinsic) {
    // e1 = 0, e3raw = 2 half_sum (theta ~ 0) or 2 half_diff (theta ~ pi).
    r.y1 = xsimd::select(r.singular, zero, s.y_diff);
    r.x1 = xsimd::select(r.singular, one, s.x_diff);
    r.y3 = xsimd::select(r.singular, s.y_sq + s.y_sq, s.y_sum);
    r.x3 = xsimd::select(r.singular, s.x_sq, s.x_sum);
  } else {
    // e3raw = 0, e1 = 2 half_sum (theta ~ 0) or -2 half_diff (theta ~ pi).
    r.y3 = xsimd::select(r.singular, zero, s.y_sum);
    r.x3 = xsimd::select(r.singular, one, s.x_sum);
    const V y_sq2 = s.y_sq + s.y_sq;
    r.y1 = xsimd::select(r.singular, xsimd::select(s.near_zero, y_sq2, -y_sq2), s.y_diff);
    r.x1 = xsimd::select(r.singular, s.x_sq, s.x_diff);
  }
  return r;
}

/// Stage 3: the outer angles, in the documented range, in the convention's order.
template <class T, class A>
[[nodiscard]] QUATREGION_BATCH_ALWAYS_INLINE euler_lanes<T, A> euler_stage_outer(
    const euler_stage2<T, A>& s, const euler_plan& p, T near_threshold) noexcept {
  using V = vec<T, A>;
  using M = mask<T, A>;
  using K = atan_constants<T>;
  V e1 = fast_atan2<T, A>(s.y1, s.x1);
  V e3 = fast_atan2<T, A>(s.y3, s.x3);
  V e2 = s.theta;
  if (!p.symmetric) {
    e3 = with_sign<T, A>(e3, p.sign);
    e2 = e2 - V(K::pio2_hi);
  }
  // atan2 is in [-pi, pi]; the documented range is (-pi, pi].
  const V pi(K::pi_hi);
  e1 = xsimd::select(e1 <= -pi, pi, e1);
  e3 = xsimd::select(e3 <= -pi, pi, e3);
  const M near = s.dist < V(near_threshold);
  if (p.intrinsic) {
    return {e3, e2, e1, s.dist, s.singular, near};
  }
  return {e1, e2, e3, s.dist, s.singular, near};
}

/// The three stages on one register.
template <class T, class A>
[[nodiscard]] QUATREGION_BATCH_ALWAYS_INLINE euler_lanes<T, A> quat_to_euler(
    const vec<T, A>& w, const vec<T, A> (&v)[3], const euler_plan& p, T singular_threshold,
    T near_threshold, mask<T, A>& abnormal) noexcept {
  return euler_stage_outer<T, A>(
      euler_stage_middle<T, A>(euler_stage_products<T, A>(w, v, p, abnormal), p,
                               singular_threshold),
      p, near_threshold);
}

/// q <- q * (cos(t/2) + sin(t/2) e_k) (detail::right_multiply_axis).
template <class T, class A>
QUATREGION_BATCH_ALWAYS_INLINE void right_multiply_axis(vec<T, A>& w, vec<T, A> (&v)[3], int k,
                                                        const vec<T, A>& c,
                                                        const vec<T, A>& s) noexcept {
  const int k1 = (k + 1) % 3;
  const int k2 = (k + 2) % 3;
  const vec<T, A> nw = c * w - s * v[k];
  const vec<T, A> nk = c * v[k] + s * w;
  const vec<T, A> n1 = c * v[k1] + s * v[k2];
  const vec<T, A> n2 = c * v[k2] - s * v[k1];
  w = nw;
  v[k] = nk;
  v[k1] = n1;
  v[k2] = n2;
}

/// canonical(): the sign that makes the first non-zero of (w, x, y, z) positive.
template <class T, class A>
QUATREGION_BATCH_ALWAYS_INLINE void canonicalize(vec<T, A>& w, vec<T, A> (&v)[3]) noexcept {
  const vec<T, A> zero(T(0));
  const mask<T, A> f2 = (v[1] < zero) | ((v[1] == zero) & (v[2] < zero));
  const mask<T, A> f1 = (v[0] < zero) | ((v[0] == zero) & f2);
  const mask<T, A> flip = (w < zero) | ((w == zero) & f1);
  w = xsimd::select(flip, -w, w);
  for (auto& c : v) {
    c = xsimd::select(flip, -c, c);
  }
}

/// Q_A(t1) Q_B(t2) Q_C(t3), canonical (detail::product_of_axes).
template <class T, class A>
QUATREGION_BATCH_ALWAYS_INLINE void euler_to_quat(const vec<T, A>& e_first,
                                                  const vec<T, A>& e_second,
                                                  const vec<T, A>& e_third, const axes_plan& ap,
                                                  vec<T, A>& w, vec<T, A> (&v)[3]) noexcept {
  const vec<T, A>& t1 = ap.reversed ? e_third : e_first;
  const vec<T, A>& t3 = ap.reversed ? e_first : e_third;
  const vec<T, A> half(T(0.5));
  // t * 0.5 is exact, the same number as the scalar path's t / 2.
  const auto sc1 = xsimd::sincos(t1 * half);
  const auto sc2 = xsimd::sincos(e_second * half);
  const auto sc3 = xsimd::sincos(t3 * half);
  w = sc1.second;
  v[0] = vec<T, A>(T(0));
  v[1] = vec<T, A>(T(0));
  v[2] = vec<T, A>(T(0));
  v[ap.a0] = sc1.first;
  right_multiply_axis<T, A>(w, v, ap.a1, sc2.second, sc2.first);
  right_multiply_axis<T, A>(w, v, ap.a2, sc3.second, sc3.first);
  canonicalize<T, A>(w, v);
}

}  // namespace quatregion::detail::simd
