/// @file batch/driver.hpp
/// The span loops behind the batch API: choose the kernel table (dispatched, inline or none),
/// run it, and recompute the rare lanes (zero, NaN, infinite, tiny or huge input) with the scalar
/// path. Store modes and per-architecture loops are in batch/kernels/.
/// IWYU pragma: private, include <quatregion/batch.hpp>
#pragma once

#include <bit>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <limits>
#include <quatregion/batch/common.hpp>
#include <quatregion/batch/threads.hpp>
#include <quatregion/euler_angles.hpp>
#include <quatregion/euler_sequence.hpp>
#include <quatregion/quaternion.hpp>
#include <quatregion/rotation_matrix.hpp>
#include <quatregion/types.hpp>
#include <span>

#if !defined(QUATREGION_BATCH_DISPATCH) && !defined(QUATREGION_BATCH_NO_XSIMD)
#if __has_include(<xsimd/xsimd.hpp>)
#define QUATREGION_BATCH_INLINE_XSIMD 1
#include <quatregion/batch/kernels.hpp>
#endif
#endif

namespace quatregion::detail {

/// isfinite on the bits (immune to -ffinite-math-only).
template <class T>
[[nodiscard]] constexpr bool finite_bits(T v) noexcept {
  if constexpr (sizeof(T) == 8) {
    return (std::bit_cast<std::uint64_t>(v) & 0x7FF0000000000000ULL) != 0x7FF0000000000000ULL;
  } else {
    return (std::bit_cast<std::uint32_t>(v) & 0x7F800000U) != 0x7F800000U;
  }
}

/// to_euler for one element whose squared norm is outside [norm_floor, norm_ceiling]:
/// invalid input (checked on the bits, so -ffinite-math-only cannot hide it), or the scalar
/// path, whose exact power-of-two rescale (detail::rescaled) covers every finite non-zero
/// scale, from subnormal components to the largest T.
template <real_scalar T>
[[nodiscard]] inline euler_result<T> batch_euler_slow(const quaternion<T>& q, euler_convention conv,
                                                      const euler_options<T>& opt) noexcept {
  const T m = std::fmax(std::fmax(std::fabs(q.w), std::fabs(q.x)),
                        std::fmax(std::fabs(q.y), std::fabs(q.z)));
  if (!finite_bits(q.w) || !finite_bits(q.x) || !finite_bits(q.y) || !finite_bits(q.z) ||
      !(m > T(0))) {
    return euler_result<T>::invalid();
  }
  return to_euler(q, conv, opt);
}

template <real_scalar T>
[[nodiscard]] constexpr bool batch_norm_abnormal(const quaternion<T>& q) noexcept {
  const T n2 = q.w * q.w + q.x * q.x + q.y * q.y + q.z * q.z;
  return !finite_bits(n2) || n2 < norm_floor<T> || n2 > norm_ceiling<T>;
}

#if defined(QUATREGION_BATCH_INLINE_XSIMD)
/// Mode 2: the table of the including TU's own instruction set (or a lower one).
template <class T>
[[nodiscard]] inline const batch_ops<T>* batch_inline_ops(simd_level level) noexcept {
  if (level == simd_level::scalar) {
    return nullptr;
  }
#if XSIMD_WITH_AVX512BW
  if (level == simd_level::automatic || level == simd_level::avx512) {
    static constexpr batch_ops<T> ops = simd::make_batch_ops<xsimd::avx512bw, T>();
    return &ops;
  }
#endif
#if XSIMD_WITH_FMA3_AVX2
  if (level == simd_level::automatic || level >= simd_level::avx2) {
    static constexpr batch_ops<T> ops = simd::make_batch_ops<xsimd::fma3<xsimd::avx2>, T>();
    return &ops;
  }
#endif
#if XSIMD_WITH_SSE2
  static constexpr batch_ops<T> ops = simd::make_batch_ops<xsimd::sse2, T>();
  return &ops;
#else
  return nullptr;
#endif
}

[[nodiscard]] constexpr simd_level batch_inline_level(simd_level level) noexcept {
  if (level == simd_level::scalar) {
    return level;
  }
#if XSIMD_WITH_AVX512BW
  if (level == simd_level::automatic || level == simd_level::avx512) {
    return simd_level::avx512;
  }
#endif
#if XSIMD_WITH_FMA3_AVX2
  if (level == simd_level::automatic || level >= simd_level::avx2) {
    return simd_level::avx2;
  }
#endif
#if XSIMD_WITH_SSE2
  return simd_level::sse2;
#else
  return simd_level::scalar;
#endif
}
#endif

/// The kernels a call at `level` runs, or nullptr for the scalar loop.
template <class T>
[[nodiscard]] inline const batch_ops<T>* batch_select(simd_level level) noexcept {
#if defined(QUATREGION_BATCH_DISPATCH)
  if constexpr (sizeof(T) == 4) {
    return batch_dispatch_f32(level);
  } else {
    return batch_dispatch_f64(level);
  }
#elif defined(QUATREGION_BATCH_INLINE_XSIMD)
  return batch_inline_ops<T>(level);
#else
  static_cast<void>(level);
  return nullptr;
#endif
}

/// Elements a call processes: the input's size, clipped (in release builds) to the outputs.
template <class... S>
[[nodiscard]] constexpr std::size_t batch_count(std::size_t n, std::size_t out,
                                                const S&... opt) noexcept {
  QUATREGION_ASSERT(out == n, "batch: output span size differs from input size");
  n = out < n ? out : n;
  ((n = (opt.empty() || opt.size() >= n) ? n : opt.size()), ...);
  QUATREGION_ASSERT(((opt.empty() || opt.size() == n) && ...),
                    "batch: status/distance span must be empty or as long as the input");
  return n;
}

/// Writes one scalar-path result into the outputs (status and distance only where requested).
template <real_scalar T>
inline void store_result(const euler_result<T>& r, std::size_t i, std::span<euler_angles<T>> out,
                         euler_status* st, T* di) noexcept {
  out[i] = r.angles;
  if (st != nullptr) {
    st[i] = r.status;
  }
  if (di != nullptr) {
    di[i] = r.distance;
  }
}

/// The library's quaternion of a record of either layout, and the layout's kernel index.
template <real_scalar T>
[[nodiscard]] constexpr quaternion<T> as_wxyz(const quaternion<T>& q) noexcept {
  return q;
}
template <real_scalar T>
[[nodiscard]] constexpr quaternion<T> as_wxyz(const batch::quaternion_xyzw<T>& q) noexcept {
  return q.wxyz();
}
template <class Q>
inline constexpr quat_order order_of = quat_order::wxyz;
template <class T>
inline constexpr quat_order order_of<batch::quaternion_xyzw<T>> = quat_order::xyzw;
template <real_scalar T>
constexpr void assign(quaternion<T>& dst, const quaternion<T>& q) noexcept {
  dst = q;
}
template <real_scalar T>
constexpr void assign(batch::quaternion_xyzw<T>& dst, const quaternion<T>& q) noexcept {
  dst = batch::quaternion_xyzw<T>::from(q);
}
/// Pointer to the first scalar of a record array (w of (w, x, y, z), x of (x, y, z, w)).
template <real_scalar T>
[[nodiscard]] inline const T* first_scalar(const quaternion<T>* q) noexcept {
  return &q->w;
}
template <real_scalar T>
[[nodiscard]] inline T* first_scalar(quaternion<T>* q) noexcept {
  return &q->w;
}
template <real_scalar T>
[[nodiscard]] inline const T* first_scalar(const batch::quaternion_xyzw<T>* q) noexcept {
  return &q->x;
}
template <real_scalar T>
[[nodiscard]] inline T* first_scalar(batch::quaternion_xyzw<T>* q) noexcept {
  return &q->x;
}

/// quaternion -> Euler over [b, e) (one thread's piece).
template <real_scalar T, class Q>
inline void batch_to_euler_range(const Q* q, std::size_t b, std::size_t e, euler_convention conv,
                                 euler_angles<T>* out, euler_status* st, T* di,
                                 const euler_options<T>& opt, const batch_ops<T>* ops) noexcept {
  const std::size_t n = e - b;
  bool slow = ops == nullptr;
  if (ops != nullptr && n > 0) {
    slow = ops->quat2euler[static_cast<int>(order_of<Q>)](
               first_scalar(q + b), n, make_euler_plan(conv), opt.singular_threshold,
               opt.near_threshold, &out[b].first, st == nullptr ? nullptr : st + b,
               di == nullptr ? nullptr : di + b) != 0;
  }
  if (!slow) {
    return;
  }
  const std::span<euler_angles<T>> all(out, e);
  for (std::size_t i = b; i < e; ++i) {
    const quaternion<T> qi = as_wxyz(q[i]);
    const bool abnormal = batch_norm_abnormal(qi);
    if (ops != nullptr && !abnormal) {
      continue;
    }
    const euler_result<T> r = abnormal ? batch_euler_slow(qi, conv, opt) : to_euler(qi, conv, opt);
    store_result(r, i, all, st, di);
  }
}

template <real_scalar T, class Q>
inline std::size_t batch_to_euler(std::span<const Q> q, euler_convention conv,
                                  std::span<euler_angles<T>> out, std::span<euler_status> status,
                                  std::span<T> distance, const euler_options<T>& opt,
                                  simd_level level) noexcept {
  const std::size_t n = batch_count(q.size(), out.size(), status, distance);
  euler_status* st = status.empty() ? nullptr : status.data();
  T* di = distance.empty() ? nullptr : distance.data();
  const batch_ops<T>* ops = batch_select<T>(level);
  batch_parallel(n, [&](std::size_t b, std::size_t e) noexcept {
    batch_to_euler_range<T, Q>(q.data(), b, e, conv, out.data(), st, di, opt, ops);
  });
  return n;
}

template <real_scalar T, class Q>
inline std::size_t batch_to_quaternion(std::span<const euler_angles<T>> e, euler_convention conv,
                                       std::span<Q> out, simd_level level) noexcept {
  const std::size_t n = batch_count(e.size(), out.size());
  const batch_ops<T>* ops = batch_select<T>(level);
  const axes_plan ap = make_axes_plan(conv);
  batch_parallel(n, [&](std::size_t b, std::size_t en) noexcept {
    if (ops != nullptr) {
      if (en > b) {
        ops->euler2quat[static_cast<int>(order_of<Q>)](&e[b].first, en - b, ap,
                                                       first_scalar(out.data() + b));
      }
      return;
    }
    for (std::size_t i = b; i < en; ++i) {
      assign(out[i], to_quaternion(e[i], conv));
    }
  });
  return n;
}

template <real_scalar T>
inline std::size_t batch_convert(std::span<const euler_angles<T>> e, euler_convention from,
                                 euler_convention to, std::span<euler_angles<T>> out,
                                 std::span<euler_status> status, std::span<T> distance,
                                 const euler_options<T>& opt, simd_level level) noexcept {
  const std::size_t n = batch_count(e.size(), out.size(), status, distance);
  euler_status* st = status.empty() ? nullptr : status.data();
  T* di = distance.empty() ? nullptr : distance.data();
  const batch_ops<T>* ops = batch_select<T>(level);
  batch_parallel(n, [&](std::size_t b, std::size_t en) noexcept {
    if (ops != nullptr) {
      if (en > b) {
        ops->euler2euler(&e[b].first, en - b, make_axes_plan(from), make_euler_plan(to),
                         opt.singular_threshold, opt.near_threshold, &out[b].first,
                         st == nullptr ? nullptr : st + b, di == nullptr ? nullptr : di + b);
      }
      return;
    }
    for (std::size_t i = b; i < en; ++i) {
      const euler_angles<T>& a = e[i];
      const euler_result<T> r =
          (!finite_bits(a.first) || !finite_bits(a.second) || !finite_bits(a.third))
              ? euler_result<T>::invalid()
              : to_euler(to_quaternion(a, from), to, opt);
      store_result(r, i, out, st, di);
    }
  });
  return n;
}

template <real_scalar T, class Q>
inline std::size_t batch_to_matrix(std::span<const Q> q, std::span<matrix3<T>> out,
                                   simd_level level) noexcept {
  const std::size_t n = batch_count(q.size(), out.size());
  // Where the records cannot be interleaved in registers (batch_ops::fast_matrix false), the
  // compiler's own vectorisation of this pure-arithmetic loop beats the kernel (the 9-scalar
  // records cost more to scatter through a buffer than to compute), so automatic runs the
  // loop there; a forced level always runs the kernel (tested).
  const batch_ops<T>* ops = batch_select<T>(level);
  if (ops != nullptr && level == simd_level::automatic && !ops->fast_matrix) {
    ops = nullptr;
  }
  batch_parallel(n, [&](std::size_t b, std::size_t e) noexcept {
    if (ops != nullptr) {
      if (e > b) {
        // The kernel's 2 / |q|^2 overflows or underflows outside [norm_floor, norm_ceiling]:
        // it says whether the piece holds such an element, and those (rare) elements take the
        // scalar path, which rescales exactly (no second pass over a well-scaled span).
        if (ops->quat2matrix[static_cast<int>(order_of<Q>)](first_scalar(q.data() + b), e - b,
                                                            out[b].data()) == 0) {
          return;
        }
        for (std::size_t i = b; i < e; ++i) {
          if (const quaternion<T> qi = as_wxyz(q[i]); batch_norm_abnormal(qi)) {
            out[i] = to_matrix(qi);
          }
        }
      }
      return;
    }
    for (std::size_t i = b; i < e; ++i) {
      out[i] = to_matrix(as_wxyz(q[i]));
    }
  });
  return n;
}

template <real_scalar T, class Q>
inline std::size_t batch_to_quaternion(std::span<const matrix3<T>> m, std::span<Q> out,
                                       simd_level level) noexcept {
  const std::size_t n = batch_count(m.size(), out.size());
  const batch_ops<T>* ops = batch_select<T>(level);
  batch_parallel(n, [&](std::size_t b, std::size_t e) noexcept {
    if (ops != nullptr) {
      if (e > b) {
        ops->matrix2quat[static_cast<int>(order_of<Q>)](m[b].data(), e - b,
                                                        first_scalar(out.data() + b));
      }
      return;
    }
    for (std::size_t i = b; i < e; ++i) {
      assign(out[i], to_quaternion(m[i]));
    }
  });
  return n;
}

/// Many vectors by one rotation: the matrix of q once (to_matrix), then m v per vector.
template <real_scalar T>
inline std::size_t batch_rotate(const quaternion<T>& q, std::span<const vector3<T>> v,
                                std::span<vector3<T>> out, simd_level level) noexcept {
  const std::size_t n = batch_count(v.size(), out.size());
  const batch_ops<T>* ops = batch_select<T>(level);
  const matrix3<T> m = to_matrix(q);
  batch_parallel(n, [&](std::size_t b, std::size_t e) noexcept {
    if (ops != nullptr) {
      if (e > b) {
        ops->rotate_one(m.data(), v[b].data(), e - b, out[b].data());
      }
      return;
    }
    for (std::size_t i = b; i < e; ++i) {
      out[i] = m * v[i];
    }
  });
  return n;
}

/// Vector i by quaternion i, as rotate(q[i], v[i]).
template <real_scalar T>
inline std::size_t batch_rotate(std::span<const quaternion<T>> q, std::span<const vector3<T>> v,
                                std::span<vector3<T>> out, simd_level level) noexcept {
  QUATREGION_ASSERT(v.size() == q.size(), "batch::rotate: as many vectors as quaternions");
  const std::size_t n = batch_count(q.size() < v.size() ? q.size() : v.size(), out.size());
  const batch_ops<T>* ops = batch_select<T>(level);
  // The kernel's 2 / |q|^2 and products need |q|^2 within [norm_floor, norm_ceiling] and
  // |v|^2 below norm_ceiling (and at least norm_floor, or v zero); the (rare) elements outside take
  // the scalar rotate, which rescales exactly, and every other element the kernel, so each
  // element's bits do not depend on its neighbours, the piece cuts or in-place use. Out of
  // place, the kernel runs first and says whether the piece held such an element (v is still
  // intact for the fix-up); in place (out overlaps v), a scan decides first and the kernel
  // runs over the stretches between such elements.
  // |v|^2 below norm_floor is out of range unless v is exactly zero (a v whose |v|^2
  // underflows to 0 may be subnormal, where the kernel's products lose precision).
  const auto zero_vector = [&](std::size_t i) noexcept -> unsigned {  // branch-free for the scan
    return static_cast<unsigned>(v[i].x() == T(0)) & static_cast<unsigned>(v[i].y() == T(0)) &
           static_cast<unsigned>(v[i].z() == T(0));
  };
  const auto in_range = [&](std::size_t i) noexcept {
    const T v2 = v[i].squaredNorm();
    return !batch_norm_abnormal(q[i]) && finite_bits(v2) && v2 <= norm_ceiling<T> &&
           (v2 >= norm_floor<T> || zero_vector(i) != 0);
  };
  const auto addr = [](const vector3<T>* p) { return reinterpret_cast<std::uintptr_t>(p); };
  const bool overlap =
      n > 0 && addr(v.data()) < addr(out.data() + n) && addr(out.data()) < addr(v.data() + n);
  batch_parallel(n, [&](std::size_t b, std::size_t e) noexcept {
    if (ops == nullptr) {
      for (std::size_t i = b; i < e; ++i) {
        out[i] = rotate(q[i], v[i]);
      }
      return;
    }
    if (!overlap) {
      if (e > b && ops->rotate_each(&q[b].w, v[b].data(), e - b, out[b].data()) != 0) {
        for (std::size_t i = b; i < e; ++i) {
          if (!in_range(i)) {
            out[i] = rotate(q[i], v[i]);
          }
        }
      }
      return;
    }
    // The scan has no early exit and no branch (& of bools), so the compiler vectorises it.
    unsigned ok = 1;
    for (std::size_t i = b; i < e; ++i) {
      const quaternion<T>& qi = q[i];
      const T n2 = qi.w * qi.w + qi.x * qi.x + qi.y * qi.y + qi.z * qi.z;  // batch_norm_abnormal
      const T v2 = v[i].squaredNorm();
      // n2 + v2 is finite iff both are (both >= 0): one bit test for the two.
      ok &= static_cast<unsigned>(finite_bits(n2 + v2)) &
            static_cast<unsigned>(n2 >= norm_floor<T>) &
            static_cast<unsigned>(n2 <= norm_ceiling<T>) &
            static_cast<unsigned>(v2 <= norm_ceiling<T>) &
            (static_cast<unsigned>(v2 >= norm_floor<T>) | zero_vector(i));
    }
    if (ok != 0) {
      if (e > b) {
        static_cast<void>(ops->rotate_each(&q[b].w, v[b].data(), e - b, out[b].data()));
      }
      return;
    }
    for (std::size_t i = b; i < e;) {
      std::size_t j = i;
      while (j < e && in_range(j)) {
        ++j;
      }
      if (j > i) {
        static_cast<void>(ops->rotate_each(&q[i].w, v[i].data(), j - i, out[i].data()));
      }
      if (j < e) {
        out[j] = rotate(q[j], v[j]);
        ++j;
      }
      i = j;
    }
  });
  return n;
}

}  // namespace quatregion::detail
