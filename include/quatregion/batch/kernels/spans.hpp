/// @file batch/kernels/spans.hpp
/// Whole-span kernels (the entries of batch_ops): alignment prologue, blocks of registers,
/// tail, store modes (partial, full, non-temporal stream) and the per-architecture table.
/// SIMD kernels of the batch conversions, templated on the xsimd architecture (see
/// batch/kernels.hpp for why every function has the architecture among its parameters).
/// IWYU pragma: private, include <quatregion/batch.hpp>
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <quatregion/batch/common.hpp>
#include <quatregion/batch/kernels/aos.hpp>
#include <quatregion/batch/kernels/lanes.hpp>
#include <quatregion/batch/kernels/math.hpp>

namespace quatregion::detail::simd {

// --- whole-span kernels (the entries of batch_ops) -------------------------------------------

/// Output records at least this large in total (bytes) are written with non-temporal stores
/// where the architecture has them (AVX-512): a span that does not fit the caches is not read
/// into them before being overwritten, which saves a third of the memory traffic of a
/// DRAM-sized quat -> Euler call (docs/benchmarks.md). Below it, ordinary stores keep the
/// output cached for the caller.
inline constexpr std::size_t stream_min_bytes = std::size_t(4) << 20;

/// Store modes of one register of records.
enum class store_mode { partial, full, stream };

/// Elements to process through the generic path before `dst` records of `rec` bytes reach a
/// 64-byte boundary (fewer than 64), or 64 if they never can (then nothing streams).
template <class T>
[[nodiscard]] inline std::size_t stream_prologue(const T* dst, std::size_t rec) noexcept {
  const auto addr = reinterpret_cast<std::uintptr_t>(dst);
  std::size_t m = 0;
  while (m < 64 && (addr + m * rec) % 64 != 0) {
    ++m;
  }
  return m;
}

/// The quaternion of one register of records loaded in memory order `O`.
template <quat_order O, class T, class A>
QUATREGION_BATCH_ALWAYS_INLINE void split_quat(const vec<T, A> (&q)[4], vec<T, A>& w,
                                               vec<T, A> (&v)[3]) noexcept {
  constexpr int s = O == quat_order::xyzw ? 0 : 1;
  w = q[O == quat_order::xyzw ? 3 : 0];
  v[0] = q[s];
  v[1] = q[s + 1];
  v[2] = q[s + 2];
}
/// The records of (w, v) in memory order `O`.
template <quat_order O, class T, class A>
QUATREGION_BATCH_ALWAYS_INLINE void join_quat(const vec<T, A>& w, const vec<T, A> (&v)[3],
                                              vec<T, A> (&q)[4]) noexcept {
  constexpr int s = O == quat_order::xyzw ? 0 : 1;
  q[O == quat_order::xyzw ? 3 : 0] = w;
  q[s] = v[0];
  q[s + 1] = v[1];
  q[s + 2] = v[2];
}
/// The identity quaternion as one record in memory order `O` (padding of partial loads).
template <quat_order O, class T>
inline constexpr std::array<T, 4> identity_record =
    O == quat_order::xyzw ? std::array<T, 4>{T(0), T(0), T(0), T(1)}
                          : std::array<T, 4>{T(1), T(0), T(0), T(0)};

template <class A, class T, store_mode Mode, quat_order O>
QUATREGION_BATCH_ALWAYS_INLINE void quat2euler_block(const T* src, std::size_t cnt,
                                                     const euler_plan& p, T singular_threshold,
                                                     T near_threshold, T* dst, euler_status* status,
                                                     T* distance,
                                                     mask<T, A>& any_abnormal) noexcept {
  using X = aos<T, A>;
  vec<T, A> q[4];
  if constexpr (Mode == store_mode::partial) {
    load_aos<T, A, 4>(src, cnt, identity_record<O, T>, q);
  } else {
    X::load4(src, q);
  }
  vec<T, A> w;
  vec<T, A> v[3];
  split_quat<O, T, A>(q, w, v);
  mask<T, A> abnormal;
  const euler_lanes<T, A> r =
      quat_to_euler<T, A>(w, v, p, singular_threshold, near_threshold, abnormal);
  any_abnormal = any_abnormal | abnormal;
  const vec<T, A> e[3] = {r.e1, r.e2, r.e3};
  if constexpr (Mode == store_mode::partial) {
    store_aos<T, A, 3>(e, cnt, dst);
    if (status != nullptr) {
      store_status<T, A>(r.singular, r.near, mask<T, A>(false), cnt, status);
    }
    if (distance != nullptr) {
      store_partial<T, A>(r.dist, cnt, distance);
    }
  } else {
    X::template store3<Mode == store_mode::stream>(e, dst);
    if (status != nullptr) {
      X::status(r.singular, r.near, status);
    }
    if (distance != nullptr) {
      r.dist.store_unaligned(distance);
    }
  }
}

template <class A, class T, quat_order O>
std::size_t quat2euler(const T* src, std::size_t n, const euler_plan& p, T singular_threshold,
                       T near_threshold, T* dst, euler_status* status, T* distance) noexcept {
  using X = aos<T, A>;
  using V = vec<T, A>;
  constexpr std::size_t W = V::size;
  constexpr std::size_t rec = 3 * sizeof(T);
  mask<T, A> bad(false);
  std::size_t b = 0;
  const auto block = [&]<store_mode M>(std::size_t cnt) QUATREGION_BATCH_LAMBDA_INLINE {
    quat2euler_block<A, T, M, O>(src + 4 * b, cnt, p, singular_threshold, near_threshold,
                                 dst + 3 * b, status == nullptr ? nullptr : status + b,
                                 distance == nullptr ? nullptr : distance + b, bad);
    b += cnt;
  };
  const std::size_t lead = stream_prologue(dst, rec);
  const bool stream = X::can_stream && n * rec >= stream_min_bytes && lead < 64;
  if (stream) {
    for (std::size_t m = lead; m > 0;) {
      const std::size_t cnt = m < W ? m : W;
      block.template operator()<store_mode::partial>(cnt);
      m -= cnt;
    }
    while (b + 2 * W <= n) {  // two registers per step: two independent dependency chains
      X::template prefetch<2 * W * 4 * sizeof(T)>(src + 4 * b);
      block.template operator()<store_mode::stream>(W);
      block.template operator()<store_mode::stream>(W);
    }
  }
  if constexpr (!X::can_stream) {
    // 4 (f64) or 8 (f32) lanes per register: chunks of C registers, one stage of
    // quat_to_euler at a time over the chunk, so that each arctangent's division -> polynomial
    // chain has C independent neighbours in the instruction stream; one register at a time
    // the out-of-order window held about two, and the kernel was latency-bound
    // (docs/benchmarks.md). The same operations per lane: the same bits.
    constexpr std::size_t C = 4;  // 4 measured best on Zen 3 (2: 10 % slower, 8: 5 %)
    while (b + C * W <= n) {
      euler_stage1<T, A> s1[C];
      euler_stage2<T, A> s2[C];
      for (std::size_t k = 0; k < C; ++k) {
        V q[4];
        X::load4(src + 4 * (b + k * W), q);
        V w;
        V v[3];
        split_quat<O, T, A>(q, w, v);
        mask<T, A> abnormal;
        s1[k] = euler_stage_products<T, A>(w, v, p, abnormal);
        bad = bad | abnormal;
      }
      for (std::size_t k = 0; k < C; ++k) {
        s2[k] = euler_stage_middle<T, A>(s1[k], p, singular_threshold);
      }
      for (std::size_t k = 0; k < C; ++k) {
        const euler_lanes<T, A> r = euler_stage_outer<T, A>(s2[k], p, near_threshold);
        const V e[3] = {r.e1, r.e2, r.e3};
        const std::size_t i = b + k * W;
        X::template store3<false>(e, dst + 3 * i);
        if (status != nullptr) {
          X::status(r.singular, r.near, status + i);
        }
        if (distance != nullptr) {
          r.dist.store_unaligned(distance + i);
        }
      }
      b += C * W;
    }
  }
  while (b + 2 * W <= n) {
    block.template operator()<store_mode::full>(W);
    block.template operator()<store_mode::full>(W);
  }
  while (b + W <= n) {
    block.template operator()<store_mode::full>(W);
  }
  if (b < n) {
    block.template operator()<store_mode::partial>(n - b);
  }
  X::fence(stream);
  return xsimd::any(bad) ? 1U : 0U;
}

template <class A, class T, store_mode Mode, quat_order O>
QUATREGION_BATCH_ALWAYS_INLINE void euler2quat_block(const T* src, std::size_t cnt,
                                                     const axes_plan& ap, T* dst) noexcept {
  using X = aos<T, A>;
  vec<T, A> e[3];
  if constexpr (Mode == store_mode::partial) {
    load_aos<T, A, 3>(src, cnt, {T(0), T(0), T(0)}, e);
  } else {
    X::load3(src, e);
  }
  vec<T, A> q[4];
  vec<T, A> w;
  vec<T, A> v[3];
  euler_to_quat<T, A>(e[0], e[1], e[2], ap, w, v);
  join_quat<O, T, A>(w, v, q);
  if constexpr (Mode == store_mode::partial) {
    store_aos<T, A, 4>(q, cnt, dst);
  } else {
    X::template store4<Mode == store_mode::stream>(q, dst);
  }
}

template <class A, class T, quat_order O>
void euler2quat(const T* src, std::size_t n, const axes_plan& ap, T* dst) noexcept {
  using X = aos<T, A>;
  constexpr std::size_t W = vec<T, A>::size;
  constexpr std::size_t rec = 4 * sizeof(T);
  std::size_t b = 0;
  const auto block = [&]<store_mode M>(std::size_t cnt) QUATREGION_BATCH_LAMBDA_INLINE {
    euler2quat_block<A, T, M, O>(src + 3 * b, cnt, ap, dst + 4 * b);
    b += cnt;
  };
  const std::size_t lead = stream_prologue(dst, rec);
  const bool stream = X::can_stream && n * rec >= stream_min_bytes && lead < 64;
  if (stream) {
    for (std::size_t m = lead; m > 0;) {
      const std::size_t cnt = m < W ? m : W;
      block.template operator()<store_mode::partial>(cnt);
      m -= cnt;
    }
    while (b + 2 * W <= n) {
      block.template operator()<store_mode::stream>(W);
      block.template operator()<store_mode::stream>(W);
    }
  }
  while (b + 2 * W <= n) {
    block.template operator()<store_mode::full>(W);
    block.template operator()<store_mode::full>(W);
  }
  while (b + W <= n) {
    block.template operator()<store_mode::full>(W);
  }
  if (b < n) {
    block.template operator()<store_mode::partial>(n - b);
  }
  X::fence(stream);
}

template <class A, class T>
void euler2euler(const T* src, std::size_t n, const axes_plan& from, const euler_plan& p,
                 T singular_threshold, T near_threshold, T* dst, euler_status* status,
                 T* distance) noexcept {
  using X = aos<T, A>;
  constexpr std::size_t W = vec<T, A>::size;
  const vec<T, A> zero(T(0));
  for (std::size_t b = 0; b < n; b += W) {
    const std::size_t cnt = n - b < W ? n - b : W;
    vec<T, A> e[3];
    if (cnt == W) {
      X::load3(src + 3 * b, e);
    } else {
      load_aos<T, A, 3>(src + 3 * b, cnt, {T(0), T(0), T(0)}, e);
    }
    // convert(): any non-finite angle is invalid input (zero angles, NaN distance).
    const mask<T, A> invalid =
        non_finite_bits<T, A>(e[0]) | non_finite_bits<T, A>(e[1]) | non_finite_bits<T, A>(e[2]);
    const vec<T, A> safe[3] = {xsimd::select(invalid, zero, e[0]),
                               xsimd::select(invalid, zero, e[1]),
                               xsimd::select(invalid, zero, e[2])};
    vec<T, A> w;
    vec<T, A> v[3];
    euler_to_quat<T, A>(safe[0], safe[1], safe[2], from, w, v);
    mask<T, A> abnormal;  // never set: the quaternion of finite angles is unit
    euler_lanes<T, A> r =
        quat_to_euler<T, A>(w, v, p, singular_threshold, near_threshold, abnormal);
    const vec<T, A> o[3] = {xsimd::select(invalid, zero, r.e1), xsimd::select(invalid, zero, r.e2),
                            xsimd::select(invalid, zero, r.e3)};
    if (cnt == W) {
      X::store3(o, dst + 3 * b);
    } else {
      store_aos<T, A, 3>(o, cnt, dst + 3 * b);
    }
    if (status != nullptr) {
      store_status<T, A>(r.singular, r.near, invalid, cnt, status + b);
    }
    if (distance != nullptr) {
      store_partial<T, A>(
          xsimd::select(invalid, vec<T, A>(std::numeric_limits<T>::quiet_NaN()), r.dist), cnt,
          distance + b);
    }
  }
}

/// The loop of a whole-span kernel writing records of `rec` bytes to `dst`: for outputs of at
/// least stream_min_bytes on an architecture with non-temporal stores, partial blocks up to a
/// 64-byte boundary of dst and then streamed full blocks; else full blocks; then the tail.
/// `block.template operator()<Mode>(cnt)` converts cnt (<= W) records and advances.
template <class A, class T, class Block>
QUATREGION_BATCH_ALWAYS_INLINE void span_loop(std::size_t n, std::size_t& b, const T* dst,
                                              std::size_t rec, const Block& block) noexcept {
  using X = aos<T, A>;
  constexpr std::size_t W = vec<T, A>::size;
  const std::size_t lead = stream_prologue(dst, rec);
  const bool stream = X::can_stream && n * rec >= stream_min_bytes && lead < 64;
  if (stream) {
    for (std::size_t m = lead; m > 0 && b < n;) {
      const std::size_t cnt = m < W ? m : W;
      block.template operator()<store_mode::partial>(cnt < n - b ? cnt : n - b);
      m -= cnt;
    }
    while (b + 2 * W <= n) {
      block.template operator()<store_mode::stream>(W);
      block.template operator()<store_mode::stream>(W);
    }
  }
  while (b + 2 * W <= n) {
    block.template operator()<store_mode::full>(W);
    block.template operator()<store_mode::full>(W);
  }
  while (b + W <= n) {
    block.template operator()<store_mode::full>(W);
  }
  if (b < n) {
    block.template operator()<store_mode::partial>(n - b);
  }
  X::fence(stream);
}

/// The matrix of quat_to_matrix from s = 2 / |q|^2.
template <class T, class A>
QUATREGION_BATCH_ALWAYS_INLINE void quat_to_matrix_scaled(const vec<T, A>& w,
                                                          const vec<T, A> (&v)[3],
                                                          const vec<T, A>& s,
                                                          vec<T, A> (&m)[9]) noexcept {
  using V = vec<T, A>;
  const V one(T(1));
  const V &x = v[0], &y = v[1], &z = v[2];
  // The products in the scalar path's order ((s x) y, (s w) x, ...): the same roundings.
  const V sx = s * x, sy = s * y, sz = s * z, sw = s * w;
  const V xx = sx * x, yy = sy * y, zz = sz * z;
  const V xy = sx * y, xz = sx * z, yz = sy * z;
  const V wx = sw * x, wy = sw * y, wz = sw * z;
  m[0] = one - (yy + zz);  // column 0
  m[1] = xy + wz;
  m[2] = xz - wy;
  m[3] = xy - wz;  // column 1
  m[4] = one - (xx + zz);
  m[5] = yz + wx;
  m[6] = xz + wy;  // column 2
  m[7] = yz - wx;
  m[8] = one - (xx + yy);
}

/// |q|^2 of one register; lanes outside [norm_floor, norm_ceiling] (or not finite) are
/// cleared in `in_range` (comparisons are false for NaN, and inf exceeds the ceiling: two
/// compares and two ands, where a separate non-finite test took three operations more).
template <class T, class A>
QUATREGION_BATCH_ALWAYS_INLINE vec<T, A> checked_norm2(const vec<T, A>& w, const vec<T, A> (&v)[3],
                                                       mask<T, A>& in_range) noexcept {
  using V = vec<T, A>;
  const V n2 = w * w + v[0] * v[0] + v[1] * v[1] + v[2] * v[2];
  in_range = in_range & (n2 >= V(norm_floor<T>)) & (n2 <= V(norm_ceiling<T>));
  return n2;
}

/// The column-major matrix of one register of quaternions (to_matrix, Eq. 30: s = 2 / |q|^2
/// makes it norm-invariant).
template <class T, class A>
QUATREGION_BATCH_ALWAYS_INLINE void quat_to_matrix(const vec<T, A>& w, const vec<T, A> (&v)[3],
                                                   vec<T, A> (&m)[9],
                                                   mask<T, A>& in_range) noexcept {
  using V = vec<T, A>;
  quat_to_matrix_scaled<T, A>(w, v, V(T(2)) / checked_norm2<T, A>(w, v, in_range), m);
}
/// @return non-zero if some element's squared norm is outside [norm_floor, norm_ceiling]
/// (its matrix is then the caller's to redo on the scalar path, which rescales exactly).
template <class A, class T, quat_order O>
std::size_t quat2matrix(const T* src, std::size_t n, T* dst) noexcept {
  // dst: column-major 3x3 records, m(r, c) at r + 3 c (Eigen's storage of matrix3).
  using X = aos<T, A>;
  using V = vec<T, A>;
  mask<T, A> ok(true);
  std::size_t b = 0;
  const auto block = [&]<store_mode M>(std::size_t cnt) QUATREGION_BATCH_LAMBDA_INLINE {
    V q[4];
    if constexpr (M == store_mode::partial) {
      load_aos<T, A, 4>(src + 4 * b, cnt, identity_record<O, T>, q);
    } else {
      X::load4(src + 4 * b, q);
    }
    V w;
    V v[3];
    split_quat<O, T, A>(q, w, v);
    V m[9];
    quat_to_matrix<T, A>(w, v, m, ok);
    if constexpr (M == store_mode::partial) {
      store_aos<T, A, 9>(m, cnt, dst + 9 * b);
    } else {
      X::template store9<false>(m, dst + 9 * b);
    }
    b += cnt;
  };
  // Ordinary stores at every size. Streaming the whole lines (aos::store9<true>) measured
  // 1.7x faster than Eigen at N = 1e6 f64 when the same output is rewritten many times, but
  // 3x slower than Eigen on an output whose pages were just mapped (a fresh vector: the
  // kernel's page zeroing leaves the lines dirty in the cache, and each non-temporal store
  // must first evict one), which is the common first call; docs/benchmarks.md.
  constexpr std::size_t W = V::size;
  // Chunks of C registers in passes, as matrix2quat: the squared norms, the C divisions back
  // to back, then the products and the stores.
  constexpr std::size_t C = 8;
  const auto chunk = [&]() QUATREGION_BATCH_LAMBDA_INLINE {
    V q[C][4];
    V s[C];
    for (std::size_t k = 0; k < C; ++k) {
      X::load4(src + 4 * (b + k * W), q[k]);
      V w;
      V v[3];
      split_quat<O, T, A>(q[k], w, v);
      s[k] = checked_norm2<T, A>(w, v, ok);
    }
    for (std::size_t k = 0; k < C; ++k) {
      s[k] = V(T(2)) / s[k];
    }
    for (std::size_t k = 0; k < C; ++k) {
      V w;
      V v[3];
      split_quat<O, T, A>(q[k], w, v);
      V m[9];
      quat_to_matrix_scaled<T, A>(w, v, s[k], m);
      X::template store9<false>(m, dst + 9 * (b + k * W));
    }
    b += C * W;
  };
  if constexpr (!X::can_stream) {  // measured on AVX2; AVX-512 keeps its measured loop
    while (b + C * W <= n) {
      chunk();
    }
  }
  while (b + 2 * W <= n) {
    block.template operator()<store_mode::full>(W);
    block.template operator()<store_mode::full>(W);
  }
  while (b + W <= n) {
    block.template operator()<store_mode::full>(W);
  }
  if (b < n) {
    block.template operator()<store_mode::partial>(n - b);
  }
  return xsimd::all(ok) ? 0U : 1U;
}

/// Shepperd/Markley on one register of column-major matrices: the four branches of
/// to_quaternion(matrix3) as selects, not yet normalised (normalize_canonical with
/// inverse_norm renormalises it and makes it canonical, w >= 0).
template <class T, class A>
QUATREGION_BATCH_ALWAYS_INLINE void matrix_to_quat_raw(const vec<T, A> (&m)[9], vec<T, A>& w,
                                                       vec<T, A> (&v)[3]) noexcept {
  using V = vec<T, A>;
  using M = mask<T, A>;
  const V one(T(1));
  const V m00 = m[0], m10 = m[1], m20 = m[2], m01 = m[3], m11 = m[4], m21 = m[5], m02 = m[6],
          m12 = m[7], m22 = m[8];
  const V tr = m00 + m11 + m22;
  // The branches in the scalar path's priority: c0, else c1, else c2, else the last. Every
  // select below tests them in that order, so c1 and c2 need not exclude the earlier ones (a
  // mask negation costs a 128-bit split and rejoin in xsimd's AVX2 code).
  const M c0 = (tr >= m00) & (tr >= m11) & (tr >= m22);
  const M c1 = (m00 >= m11) & (m00 >= m22);
  const M c2 = m11 >= m22;
  const V arg =
      xsimd::select(c0, one + tr,
                    xsimd::select(c1, one + m00 - m11 - m22,
                                  xsimd::select(c2, one - m00 + m11 - m22, one - m00 - m11 + m22)));
  // The scalar path's quaternion of branch k is (arg_k, d, s, s) / (2 sqrt(arg_k)) in some
  // order, renormalised: the same direction is (arg_k, d, s, s) normalised directly, one
  // square root and one division per lane instead of two roots and eight divisions (the
  // divider bounds this kernel). Each step rounds once more or less than the scalar one: the
  // components agree to a few ulp (tests/batch/matrix_test.cpp).
  const V d21 = m21 - m12, d02 = m02 - m20, d10 = m10 - m01;
  const V s01 = m01 + m10, s02 = m02 + m20, s12 = m12 + m21;
  w = xsimd::select(c0, arg, xsimd::select(c1, d21, xsimd::select(c2, d02, d10)));
  v[0] = xsimd::select(c0, d21, xsimd::select(c1, arg, xsimd::select(c2, s01, s02)));
  v[1] = xsimd::select(c0, d02, xsimd::select(c1, s01, xsimd::select(c2, arg, s12)));
  v[2] = xsimd::select(c0, d10, xsimd::select(c1, s02, xsimd::select(c2, s12, arg)));
}

/// The last step of matrix_to_quat: (w, v) divided by its norm and made canonical.
template <class T, class A>
QUATREGION_BATCH_ALWAYS_INLINE void normalize_canonical(vec<T, A>& w, vec<T, A> (&v)[3],
                                                        const vec<T, A>& inv) noexcept {
  w = w * inv;
  for (auto& c : v) {
    c = c * inv;
  }
  canonicalize<T, A>(w, v);
}
/// 1 / |(w, v)| for normalize_canonical.
template <class T, class A>
QUATREGION_BATCH_ALWAYS_INLINE vec<T, A> inverse_norm(const vec<T, A>& w,
                                                      const vec<T, A> (&v)[3]) noexcept {
  return vec<T, A>(T(1)) / xsimd::sqrt(w * w + v[0] * v[0] + v[1] * v[1] + v[2] * v[2]);
}

template <class A, class T, quat_order O>
void matrix2quat(const T* src, std::size_t n, T* dst) noexcept {
  using X = aos<T, A>;
  using V = vec<T, A>;
  constexpr std::size_t W = V::size;
  std::size_t b = 0;
  const auto block = [&]<store_mode M>(std::size_t cnt) QUATREGION_BATCH_LAMBDA_INLINE {
    V m[9];
    if constexpr (M == store_mode::partial) {
      load_aos<T, A, 9>(src + 9 * b, cnt, {T(1), T(0), T(0), T(0), T(1), T(0), T(0), T(0), T(1)},
                        m);
    } else {
      X::load9(src + 9 * b, m);
    }
    V w;
    V v[3];
    matrix_to_quat_raw<T, A>(m, w, v);
    normalize_canonical<T, A>(w, v, inverse_norm<T, A>(w, v));
    V q[4];
    join_quat<O, T, A>(w, v, q);
    if constexpr (M == store_mode::partial) {
      store_aos<T, A, 4>(q, cnt, dst + 4 * b);
    } else {
      X::template store4<M == store_mode::stream>(q, dst + 4 * b);
    }
    b += cnt;
  };
  // Whole chunks of C registers in three passes: the unnormalised quaternions, then the C
  // square roots and divisions, then the scaling and the stores. One register at a time, the
  // sqrt -> division -> store chain (~90 cycles) kept about two registers in flight and the
  // kernel latency-bound (16 cycles per f64 record on Zen 3); in passes, the divider works on
  // independent lanes back to back (docs/benchmarks.md). The same operations on each lane, so
  // the same bits as one register at a time.
  constexpr std::size_t C = 8;
  const auto chunk = [&]() QUATREGION_BATCH_LAMBDA_INLINE {
    V wv[C][4];
    V inv[C];
    for (std::size_t k = 0; k < C; ++k) {
      V m[9];
      X::load9(src + 9 * (b + k * W), m);
      V v[3];
      matrix_to_quat_raw<T, A>(m, wv[k][0], v);
      wv[k][1] = v[0];
      wv[k][2] = v[1];
      wv[k][3] = v[2];
    }
    for (std::size_t k = 0; k < C; ++k) {
      const V v[3] = {wv[k][1], wv[k][2], wv[k][3]};
      inv[k] = inverse_norm<T, A>(wv[k][0], v);
    }
    for (std::size_t k = 0; k < C; ++k) {
      V w = wv[k][0];
      V v[3] = {wv[k][1], wv[k][2], wv[k][3]};
      normalize_canonical<T, A>(w, v, inv[k]);
      V q[4];
      join_quat<O, T, A>(w, v, q);
      X::template store4<false>(q, dst + 4 * (b + k * W));
    }
    b += C * W;
  };
  if constexpr (!X::can_stream) {  // measured on AVX2; AVX-512 keeps its measured loop
    while (b + C * W <= n) {
      chunk();
    }
  }
  span_loop<A, T>(n, b, dst, 4 * sizeof(T), block);  // the rest (on AVX-512: everything)
}

/// out[i] = m v[i] for one column-major matrix m (batch::rotate by one rotation): the vectors
/// transposed to registers of components, three fused multiply-adds per component (the same
/// order in every path, so every thread count gives the same bits). Measured: reading the
/// interleaved records directly with 15 masked unaligned loads per 3 registers (no
/// transposes) was slower here (line-splitting loads), docs/benchmarks.md. On AVX2 the
/// records move partly by 256-bit loads and stores, 4 registers per step
/// (aos::load3x2/store3x2: 5 loads or stores per register instead of 6).
template <class A, class T>
void rotate_one(const T* m, const T* src, std::size_t n, T* dst) noexcept {
  using X = aos<T, A>;
  using V = vec<T, A>;
  const V m00(m[0]), m10(m[1]), m20(m[2]), m01(m[3]), m11(m[4]), m21(m[5]), m02(m[6]), m12(m[7]),
      m22(m[8]);
  std::size_t b = 0;
  // m v for one register of vectors, in the one order every path uses.
  const auto apply = [&](const V(&v)[3], V(&o)[3]) QUATREGION_BATCH_LAMBDA_INLINE {
    o[0] = xsimd::fma(m02, v[2], xsimd::fma(m01, v[1], m00 * v[0]));
    o[1] = xsimd::fma(m12, v[2], xsimd::fma(m11, v[1], m10 * v[0]));
    o[2] = xsimd::fma(m22, v[2], xsimd::fma(m21, v[1], m20 * v[0]));
  };
  const auto block = [&]<store_mode M>(std::size_t cnt) QUATREGION_BATCH_LAMBDA_INLINE {
    V v[3];
    if constexpr (M == store_mode::partial) {
      load_aos<T, A, 3>(src + 3 * b, cnt, {T(0), T(0), T(0)}, v);
    } else {
      X::load3(src + 3 * b, v);
    }
    V o[3];
    apply(v, o);
    if constexpr (M == store_mode::partial) {
      store_aos<T, A, 3>(o, cnt, dst + 3 * b);
    } else {
      X::template store3<M == store_mode::stream>(o, dst + 3 * b);
    }
    b += cnt;
  };
  if constexpr (requires(const V(&o)[3]) { X::store3x2(o, o, dst); }) {
    constexpr std::size_t W = V::size;
    constexpr std::size_t U = 4;  // registers per step: 2, 4 and 8 measured, 4 best (Zen 3)
    while (b + U * W <= n) {
      V v[U][3];
      for (std::size_t h = 0; h < U; h += 2) {
        X::load3x2(src + 3 * (b + h * W), v[h], v[h + 1]);
      }
      V o[U][3];
      for (std::size_t h = 0; h < U; ++h) {
        apply(v[h], o[h]);
      }
      for (std::size_t h = 0; h < U; h += 2) {
        X::store3x2(o[h], o[h + 1], dst + 3 * (b + h * W));
      }
      b += U * W;
    }
  }
  span_loop<A, T>(n, b, dst, 3 * sizeof(T), block);
}

/// out[i] = rotate(q[i], v[i]): v + w t + u x t with t = (2 / |q|^2) u x v (Eq. 28,
/// norm-invariant as the scalar rotate).
/// @return non-zero if some element is outside the kernel's range (batch_ops::rotate_each)
template <class A, class T>
std::size_t rotate_each(const T* q, const T* src, std::size_t n, T* dst) noexcept {
  using X = aos<T, A>;
  using V = vec<T, A>;
  mask<T, A> ok(true);
  std::size_t b = 0;
  // |q|^2 of one register; lanes whose |q|^2 or |v|^2 leave the kernel's range clear `ok`
  // (comparisons are false for NaN, and inf exceeds the ceiling).
  const auto norm2 = [&](const V(&r)[4], const V(&v)[3]) QUATREGION_BATCH_LAMBDA_INLINE {
    const V n2 = r[0] * r[0] + r[1] * r[1] + r[2] * r[2] + r[3] * r[3];
    const V v2 = v[0] * v[0] + v[1] * v[1] + v[2] * v[2];
    // |v|^2 below the floor is out of range unless v is exactly zero: a v whose |v|^2
    // underflows to 0 can still be subnormal, where the products lose their precision.
    const V zero(T(0));
    ok = ok & (n2 >= V(norm_floor<T>)) & (n2 <= V(norm_ceiling<T>)) & (v2 <= V(norm_ceiling<T>)) &
         ((v2 >= V(norm_floor<T>)) | ((v[0] == zero) & (v[1] == zero) & (v[2] == zero)));
    return n2;
  };
  // The rotated vectors from s = 2 / |q|^2.
  const auto rotated = [](const V(&r)[4], const V(&v)[3], const V& s, V(&o)[3])
                           QUATREGION_BATCH_LAMBDA_INLINE {
                             const V &w = r[0], &x = r[1], &y = r[2], &z = r[3];
                             const V t0 = s * (y * v[2] - z * v[1]);
                             const V t1 = s * (z * v[0] - x * v[2]);
                             const V t2 = s * (x * v[1] - y * v[0]);
                             o[0] = v[0] + w * t0 + (y * t2 - z * t1);
                             o[1] = v[1] + w * t1 + (z * t0 - x * t2);
                             o[2] = v[2] + w * t2 + (x * t1 - y * t0);
                           };
  const auto block = [&]<store_mode M>(std::size_t cnt) QUATREGION_BATCH_LAMBDA_INLINE {
    V r[4];
    V v[3];
    if constexpr (M == store_mode::partial) {
      load_aos<T, A, 4>(q + 4 * b, cnt, {T(1), T(0), T(0), T(0)}, r);
      load_aos<T, A, 3>(src + 3 * b, cnt, {T(0), T(0), T(0)}, v);
    } else {
      X::load4(q + 4 * b, r);
      X::load3(src + 3 * b, v);
    }
    const V s = V(T(2)) / norm2(r, v);
    V o[3];
    rotated(r, v, s, o);
    if constexpr (M == store_mode::partial) {
      store_aos<T, A, 3>(o, cnt, dst + 3 * b);
    } else {
      X::template store3<M == store_mode::stream>(o, dst + 3 * b);
    }
    b += cnt;
  };
  // Chunks of C registers in passes, as quat2matrix: the norms, the C divisions back to
  // back, then the products and the stores (the same operations on each lane).
  constexpr std::size_t W = V::size;
  constexpr std::size_t C = 4;  // 2, 4 and 8 measured; 4 best at f32 and f64 (Zen 3)
  const auto chunk = [&]() QUATREGION_BATCH_LAMBDA_INLINE {
    V r[C][4];
    V v[C][3];
    V s[C];
    for (std::size_t k = 0; k < C; ++k) {
      X::load4(q + 4 * (b + k * W), r[k]);
      X::load3(src + 3 * (b + k * W), v[k]);
      s[k] = norm2(r[k], v[k]);
    }
    for (std::size_t k = 0; k < C; ++k) {
      s[k] = V(T(2)) / s[k];
    }
    for (std::size_t k = 0; k < C; ++k) {
      V o[3];
      rotated(r[k], v[k], s[k], o);
      X::template store3<false>(o, dst + 3 * (b + k * W));
    }
    b += C * W;
  };
  if constexpr (!X::can_stream) {  // measured on AVX2; AVX-512 keeps its measured loop
    while (b + C * W <= n) {
      chunk();
    }
  }
  span_loop<A, T>(n, b, dst, 3 * sizeof(T), block);
  return xsimd::all(ok) ? 0U : 1U;
}

/// The table of one architecture.
template <class A, class T>
[[nodiscard]] constexpr batch_ops<T> make_batch_ops() noexcept {
  constexpr auto wxyz = quat_order::wxyz;
  constexpr auto xyzw = quat_order::xyzw;
  return {{&quat2euler<A, T, wxyz>, &quat2euler<A, T, xyzw>},
          {&euler2quat<A, T, wxyz>, &euler2quat<A, T, xyzw>},
          &euler2euler<A, T>,
          {&quat2matrix<A, T, wxyz>, &quat2matrix<A, T, xyzw>},
          {&matrix2quat<A, T, wxyz>, &matrix2quat<A, T, xyzw>},
          &rotate_one<A, T>,
          &rotate_each<A, T>,
          aos<T, A>::fast};
}

}  // namespace quatregion::detail::simd
