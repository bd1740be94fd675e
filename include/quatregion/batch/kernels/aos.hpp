/// @file batch/kernels/aos.hpp
/// Array-of-structs records <-> registers: the generic padded loads and stores, and the
/// in-register transposes of AVX2 (128-bit halves and in-lane shuffles) and AVX-512
/// (two-source permutes).
/// SIMD kernels of the batch conversions, templated on the xsimd architecture (see
/// batch/kernels.hpp for why every function has the architecture among its parameters).
/// IWYU pragma: private, include <quatregion/batch.hpp>
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <cstring>
#include <quatregion/batch/common.hpp>
#include <quatregion/batch/kernels/math.hpp>
#include <utility>

#if XSIMD_WITH_AVX512F || XSIMD_WITH_AVX2
#include <immintrin.h>
#endif

namespace quatregion::detail::simd {

// --- AoS <-> registers ---------------------------------------------------------------------

/// Loads `count` (<= lanes) consecutive records of `Stride` scalars into Stride registers,
/// padding the missing lanes with `pad` (the generic path, and every architecture's tail).
template <class T, class A, std::size_t Stride>
inline void load_aos(const T* src, std::size_t count, const std::array<T, Stride>& pad,
                     vec<T, A> (&out)[Stride]) noexcept {
  constexpr std::size_t W = vec<T, A>::size;
  alignas(A::alignment()) T buf[Stride][W];
  for (std::size_t l = 0; l < W; ++l) {
    for (std::size_t c = 0; c < Stride; ++c) {
      buf[c][l] = l < count ? src[l * Stride + c] : pad[c];
    }
  }
  for (std::size_t c = 0; c < Stride; ++c) {
    out[c] = vec<T, A>::load_aligned(buf[c]);
  }
}

template <class T, class A, std::size_t Stride>
inline void store_aos(const vec<T, A> (&in)[Stride], std::size_t count, T* dst) noexcept {
  constexpr std::size_t W = vec<T, A>::size;
  alignas(A::alignment()) T buf[Stride][W];
  for (std::size_t c = 0; c < Stride; ++c) {
    in[c].store_aligned(buf[c]);
  }
  for (std::size_t l = 0; l < count; ++l) {
    for (std::size_t c = 0; c < Stride; ++c) {
      dst[l * Stride + c] = buf[c][l];
    }
  }
}

/// Status codes of `count` lanes: invalid -> invalid_input, else singular, else near ->
/// near_singular, else regular.
template <class T, class A>
inline void store_status(const mask<T, A>& singular, const mask<T, A>& near,
                         const mask<T, A>& invalid, std::size_t count, euler_status* dst) noexcept {
  using V = vec<T, A>;
  auto code_of = [](euler_status e) { return V(T(static_cast<int>(e))); };
  const V code =
      xsimd::select(invalid, code_of(euler_status::invalid_input),
                    xsimd::select(singular, code_of(euler_status::singular),
                                  xsimd::select(near, code_of(euler_status::near_singular),
                                                code_of(euler_status::regular))));
  alignas(A::alignment()) T buf[V::size];
  code.store_aligned(buf);
  for (std::size_t l = 0; l < count; ++l) {
    dst[l] = static_cast<euler_status>(static_cast<int>(buf[l]));
  }
}

template <class T, class A>
inline void store_partial(const vec<T, A>& x, std::size_t count, T* dst) noexcept {
  if (count == vec<T, A>::size) {
    x.store_unaligned(dst);
    return;
  }
  alignas(A::alignment()) T buf[vec<T, A>::size];
  x.store_aligned(buf);
  for (std::size_t l = 0; l < count; ++l) {
    dst[l] = buf[l];
  }
}

/// Input bytes ahead of the current step that the streaming loops prefetch (AVX-512).
inline constexpr std::size_t prefetch_ahead = 2048;

/// In-register (de)interleaving of whole registers of records, per architecture. The
/// primary template is the generic path (through a buffer); `fast` says a specialisation
/// with shuffles exists.
template <class T, class A, class Enable = void>
struct aos {
  static constexpr bool fast = false;
  static constexpr bool can_stream = false;
  static void fence(bool) noexcept {}
  template <std::size_t Bytes>
  static void prefetch(const T*) noexcept {}
  QUATREGION_BATCH_ALWAYS_INLINE static void load4(const T* src, vec<T, A> (&out)[4]) noexcept {
    load_aos<T, A, 4>(src, vec<T, A>::size, {T(1), T(0), T(0), T(0)}, out);
  }
  QUATREGION_BATCH_ALWAYS_INLINE static void load3(const T* src, vec<T, A> (&out)[3]) noexcept {
    load_aos<T, A, 3>(src, vec<T, A>::size, {T(0), T(0), T(0)}, out);
  }
  template <bool Stream = false>
  QUATREGION_BATCH_ALWAYS_INLINE static void store4(const vec<T, A> (&in)[4], T* dst) noexcept {
    store_aos<T, A, 4>(in, vec<T, A>::size, dst);
  }
  template <bool Stream = false>
  QUATREGION_BATCH_ALWAYS_INLINE static void store3(const vec<T, A> (&in)[3], T* dst) noexcept {
    store_aos<T, A, 3>(in, vec<T, A>::size, dst);
  }
  QUATREGION_BATCH_ALWAYS_INLINE static void load9(const T* src, vec<T, A> (&out)[9]) noexcept {
    load_aos<T, A, 9>(src, vec<T, A>::size, {T(0), T(0), T(0), T(0), T(0), T(0), T(0), T(0), T(0)},
                      out);
  }
  template <bool Stream = false>
  QUATREGION_BATCH_ALWAYS_INLINE static void store9(const vec<T, A> (&in)[9], T* dst) noexcept {
    store_aos<T, A, 9>(in, vec<T, A>::size, dst);
  }
  QUATREGION_BATCH_ALWAYS_INLINE static void status(const mask<T, A>& singular,
                                                    const mask<T, A>& near,
                                                    euler_status* dst) noexcept {
    store_status<T, A>(singular, near, mask<T, A>(false), vec<T, A>::size, dst);
  }
};

#if XSIMD_WITH_AVX2
template <class T, class A>
struct aos<T, A, std::enable_if_t<std::is_base_of_v<xsimd::avx2, A>>> {
  static constexpr bool fast = true;  // 9-scalar records too (load9, store9)
  static constexpr bool can_stream = false;
  static void fence(bool) noexcept {}
  template <std::size_t Bytes>
  static void prefetch(const T*) noexcept {}
  using V = vec<T, A>;
  static constexpr std::size_t W = V::size;

  /// Two 4 x 4 transposes of floats, one per 128-bit lane (in-lane shuffles only). Doubles
  /// need no such step: load_pairs and store_pairs move them by 128-bit halves.
  QUATREGION_BATCH_ALWAYS_INLINE static void transpose4(__m256 (&r)[4]) noexcept {
    static_assert(sizeof(T) == 4);
    const __m256 t0 = _mm256_unpacklo_ps(r[0], r[1]), t1 = _mm256_unpackhi_ps(r[0], r[1]);
    const __m256 t2 = _mm256_unpacklo_ps(r[2], r[3]), t3 = _mm256_unpackhi_ps(r[2], r[3]);
    r[0] = _mm256_shuffle_ps(t0, t2, 0x44);
    r[1] = _mm256_shuffle_ps(t0, t2, 0xEE);
    r[2] = _mm256_shuffle_ps(t1, t3, 0x44);
    r[3] = _mm256_shuffle_ps(t1, t3, 0xEE);
  }

  /// Two 128-bit loads into the low and the high lane: the cross-lane half of a transpose
  /// done by the loads themselves (for doubles: two scalars of record l and of record l + 2).
  QUATREGION_BATCH_ALWAYS_INLINE static __m256d ld_pair(const double* lo,
                                                        const double* hi) noexcept {
    return _mm256_insertf128_pd(_mm256_castpd128_pd256(_mm_loadu_pd(lo)), _mm_loadu_pd(hi), 1);
  }
  QUATREGION_BATCH_ALWAYS_INLINE static __m256 ld_pair(const float* lo, const float* hi) noexcept {
    return _mm256_insertf128_ps(_mm256_castps128_ps256(_mm_loadu_ps(lo)), _mm_loadu_ps(hi), 1);
  }
  /// One lane of v to memory.
  QUATREGION_BATCH_ALWAYS_INLINE static void st_low(double* p, __m256d v) noexcept {
    _mm_storeu_pd(p, _mm256_castpd256_pd128(v));
  }
  QUATREGION_BATCH_ALWAYS_INLINE static void st_low(float* p, __m256 v) noexcept {
    _mm_storeu_ps(p, _mm256_castps256_ps128(v));
  }
  QUATREGION_BATCH_ALWAYS_INLINE static void st_high(double* p, __m256d v) noexcept {
    _mm_storeu_pd(p, _mm256_extractf128_pd(v, 1));
  }
  QUATREGION_BATCH_ALWAYS_INLINE static void st_high(float* p, __m256 v) noexcept {
    _mm_storeu_ps(p, _mm256_extractf128_ps(v, 1));
  }
  /// The inverse of ld_pair: the low lane to `lo`, the high lane to `hi`.
  QUATREGION_BATCH_ALWAYS_INLINE static void st_pair(double* lo, double* hi, __m256d v) noexcept {
    st_low(lo, v);
    st_high(hi, v);
  }
  QUATREGION_BATCH_ALWAYS_INLINE static void st_pair(float* lo, float* hi, __m256 v) noexcept {
    st_low(lo, v);
    st_high(hi, v);
  }
  /// Scalars (j, j + 1) of the W = 4 double records at `src` (stride `S`) -> the registers of
  /// components j and j + 1, in record order: two ld_pair and two in-lane unpacks.
  template <std::size_t S>
  QUATREGION_BATCH_ALWAYS_INLINE static void load_pairs(const double* src, std::size_t j, V& a,
                                                        V& b) noexcept {
    const __m256d r02 = ld_pair(src + j, src + 2 * S + j);
    const __m256d r13 = ld_pair(src + S + j, src + 3 * S + j);
    a = V(_mm256_unpacklo_pd(r02, r13));
    b = V(_mm256_unpackhi_pd(r02, r13));
  }
  /// The inverse of load_pairs.
  template <std::size_t S>
  QUATREGION_BATCH_ALWAYS_INLINE static void store_pairs(const V& a, const V& b, std::size_t j,
                                                         double* dst) noexcept {
    st_pair(dst + j, dst + 2 * S + j, _mm256_unpacklo_pd(a, b));
    st_pair(dst + S + j, dst + 3 * S + j, _mm256_unpackhi_pd(a, b));
  }

  QUATREGION_BATCH_ALWAYS_INLINE static void load4(const T* src, V (&out)[4]) noexcept {
    if constexpr (sizeof(T) == 8) {
      load_pairs<4>(src, 0, out[0], out[1]);
      load_pairs<4>(src, 2, out[2], out[3]);
    } else {  // record k in the low lane, record k + 4 in the high lane
      __m256 r[4];
      for (std::size_t k = 0; k < 4; ++k) {
        r[k] = ld_pair(src + 4 * k, src + 4 * (k + 4));
      }
      transpose4(r);
      for (std::size_t k = 0; k < 4; ++k) {
        out[k] = V(r[k]);
      }
    }
  }
  template <bool Stream = false>
  QUATREGION_BATCH_ALWAYS_INLINE static void store4(const V (&in)[4], T* dst) noexcept {
    if constexpr (sizeof(T) == 8) {
      store_pairs<4>(in[0], in[1], 0, dst);
      store_pairs<4>(in[2], in[3], 2, dst);
    } else {
      __m256 r[4] = {in[0], in[1], in[2], in[3]};
      transpose4(r);
      for (std::size_t k = 0; k < 4; ++k) {
        st_pair(dst + 4 * k, dst + 4 * (k + 4), r[k]);
      }
    }
  }
  /// 256-bit registers of T (for the pieces of 3-scalar records below).
  using R = typename V::register_type;
  /// Scalars per 128-bit piece.
  static constexpr std::size_t P = 16 / sizeof(T);
  /// W records of 3 scalars are 6 pieces of 128 bits: piece k (k < 3) of the low-lane records
  /// and piece k of the high-lane ones (at 3 + k). pieces3 makes them from the components by
  /// in-lane shuffles only (register k: piece k low, piece 3 + k high); from_pieces3 is its
  /// inverse. 3 (double) or 9 (float) shuffles one way, 3 or 5 the other.
  QUATREGION_BATCH_ALWAYS_INLINE static void from_pieces3(const R (&m)[3], V (&out)[3]) noexcept {
    if constexpr (sizeof(T) == 8) {  // x0y0 | x2y2, z0x1 | z2x3, y1z1 | y3z3
      out[0] = V(_mm256_shuffle_pd(m[0], m[1], 0b1010));
      out[1] = V(_mm256_shuffle_pd(m[0], m[2], 0b0101));
      out[2] = V(_mm256_shuffle_pd(m[1], m[2], 0b1010));
    } else {  // per lane the SSE deinterleave of four 3-float records
      const __m256 xy = _mm256_shuffle_ps(m[1], m[2], _MM_SHUFFLE(2, 1, 3, 2));  // x2 y2 x3 y3
      const __m256 yz = _mm256_shuffle_ps(m[0], m[1], _MM_SHUFFLE(1, 0, 2, 1));  // y0 z0 y1 z1
      out[0] = V(_mm256_shuffle_ps(m[0], xy, _MM_SHUFFLE(2, 0, 3, 0)));
      out[1] = V(_mm256_shuffle_ps(yz, xy, _MM_SHUFFLE(3, 1, 2, 0)));
      out[2] = V(_mm256_shuffle_ps(yz, m[2], _MM_SHUFFLE(3, 0, 3, 1)));
    }
  }
  QUATREGION_BATCH_ALWAYS_INLINE static void pieces3(const V (&in)[3], R (&m)[3]) noexcept {
    const R x = in[0], y = in[1], z = in[2];
    if constexpr (sizeof(T) == 8) {
      m[0] = _mm256_unpacklo_pd(x, y);         // x0 y0 | x2 y2
      m[1] = _mm256_shuffle_pd(z, x, 0b1010);  // z0 x1 | z2 x3
      m[2] = _mm256_unpackhi_pd(y, z);         // y1 z1 | y3 z3
    } else {
      const __m256 a = _mm256_unpacklo_ps(x, y);                          // x0 y0 x1 y1
      const __m256 b = _mm256_shuffle_ps(z, x, _MM_SHUFFLE(1, 1, 0, 0));  // z0 z0 x1 x1
      const __m256 c = _mm256_shuffle_ps(y, z, _MM_SHUFFLE(1, 1, 1, 1));  // y1 y1 z1 z1
      const __m256 d = _mm256_unpackhi_ps(x, y);                          // x2 y2 x3 y3
      const __m256 e = _mm256_shuffle_ps(z, x, _MM_SHUFFLE(3, 3, 2, 2));  // z2 z2 x3 x3
      const __m256 g = _mm256_unpackhi_ps(y, z);                          // y2 z2 y3 z3
      m[0] = _mm256_shuffle_ps(a, b, _MM_SHUFFLE(2, 0, 1, 0));            // x0 y0 z0 x1
      m[1] = _mm256_shuffle_ps(c, d, _MM_SHUFFLE(1, 0, 2, 0));            // y1 z1 x2 y2
      m[2] = _mm256_shuffle_ps(e, g, _MM_SHUFFLE(3, 2, 2, 0));            // z2 x3 y3 z3
    }
  }
  QUATREGION_BATCH_ALWAYS_INLINE static R ld256(const double* p) noexcept {
    return _mm256_loadu_pd(p);
  }
  QUATREGION_BATCH_ALWAYS_INLINE static R ld256(const float* p) noexcept {
    return _mm256_loadu_ps(p);
  }
  QUATREGION_BATCH_ALWAYS_INLINE static void st256(double* p, __m256d v) noexcept {
    _mm256_storeu_pd(p, v);
  }
  QUATREGION_BATCH_ALWAYS_INLINE static void st256(float* p, __m256 v) noexcept {
    _mm256_storeu_ps(p, v);
  }
  /// The low lane of a, the high lane of b (a blend: no shuffle).
  QUATREGION_BATCH_ALWAYS_INLINE static R low_high(const R& a, const R& b) noexcept {
    if constexpr (sizeof(T) == 8) {
      return _mm256_blend_pd(a, b, 0b1100);
    } else {
      return _mm256_blend_ps(a, b, 0xF0);
    }
  }

  /// W records of 3 scalars -> 3 registers: the 6 pieces by 128-bit loads (ld_pair, no
  /// cross-lane shuffle) and from_pieces3.
  QUATREGION_BATCH_ALWAYS_INLINE static void load3(const T* src, V (&out)[3]) noexcept {
    const R m[3] = {ld_pair(src, src + 3 * P), ld_pair(src + P, src + 4 * P),
                    ld_pair(src + 2 * P, src + 5 * P)};
    from_pieces3(m, out);
  }
  /// The inverse of load3.
  template <bool Stream = false>
  QUATREGION_BATCH_ALWAYS_INLINE static void store3(const V (&in)[3], T* dst) noexcept {
    R m[3];
    pieces3(in, m);
    for (std::size_t k = 0; k < 3; ++k) {
      st_pair(dst + k * P, dst + (3 + k) * P, m[k]);
    }
  }
  /// 2 W records of 3 scalars <-> two register triples (used where one rotation is applied:
  /// rotate_one). Pieces 2j and 2j + 1 are one 256-bit word in memory, a register's two
  /// pieces (k and 3 + k) are not: the loads take words 0, 1 and 2 whole and blend register 0
  /// (pieces 0 and 3) and register 2 (pieces 2 and 5) out of them, register 1 by 128-bit
  /// loads; the stores write pieces 2 and 3 as one word (a blend of registers 2 and 0) and the
  /// other four by 128-bit halves. No cross-lane shuffle (Zen 1 runs vperm2f128 as 8
  /// micro-ops, docs/benchmarks.md): 5 loads or stores per register of records instead of 6.
  QUATREGION_BATCH_ALWAYS_INLINE static void load3x2(const T* src, V (&a)[3], V (&b)[3]) noexcept {
    const auto triple = [](const T* s, V(&o)[3]) QUATREGION_BATCH_LAMBDA_INLINE {
      const R w1 = ld256(s + 2 * P);  // pieces 2 and 3
      const R m[3] = {low_high(ld256(s), w1), ld_pair(s + P, s + 4 * P),
                      low_high(w1, ld256(s + 4 * P))};
      from_pieces3(m, o);
    };
    triple(src, a);
    triple(src + 6 * P, b);
  }
  QUATREGION_BATCH_ALWAYS_INLINE static void store3x2(const V (&a)[3], const V (&b)[3],
                                                      T* dst) noexcept {
    const auto triple = [](const V(&in)[3], T* d) QUATREGION_BATCH_LAMBDA_INLINE {
      R m[3];
      pieces3(in, m);
      st_low(d, m[0]);                         // piece 0
      st_pair(d + P, d + 4 * P, m[1]);         // pieces 1 and 4
      st256(d + 2 * P, low_high(m[2], m[0]));  // pieces 2 and 3
      st_high(d + 5 * P, m[2]);                // piece 5
    };
    triple(a, dst);
    triple(b, dst + 6 * P);
  }
  /// W records of 9 scalars (column-major matrices) -> 9 registers. Scalars 0..7 of each
  /// record by 128-bit loads and in-lane unpacks (double) or 4 x 4 transposes within each
  /// 128-bit lane (float); the ninth by scalar loads (a gather is
  /// slower than four or eight loads on the AVX2 machines measured). No load leaves the W
  /// records.
  QUATREGION_BATCH_ALWAYS_INLINE static void load9(const T* src, V (&out)[9]) noexcept {
    if constexpr (sizeof(T) == 8) {
      for (std::size_t j = 0; j < 8; j += 2) {
        load_pairs<9>(src, j, out[j], out[j + 1]);
      }
      out[8] = V(_mm256_set_pd(src[35], src[26], src[17], src[8]));
    } else {
      // Register k of r: record k's scalars 0..3 (low half) and record k + 4's (high half),
      // the layout transpose4 reads; s alike for scalars 4..7. The halves come from 128-bit
      // loads, so no cross-lane shuffle is needed.
      __m256 r[4];
      __m256 s[4];
      for (std::size_t k = 0; k < 4; ++k) {
        r[k] = ld_pair(src + 9 * k, src + 9 * (k + 4));
        s[k] = ld_pair(src + 9 * k + 4, src + 9 * (k + 4) + 4);
      }
      out[8] =
          V(_mm256_set_ps(src[71], src[62], src[53], src[44], src[35], src[26], src[17], src[8]));
      transpose4(r);
      transpose4(s);
      for (std::size_t k = 0; k < 4; ++k) {
        out[k] = V(r[k]);
        out[4 + k] = V(s[k]);
      }
    }
  }
  /// The inverse of load9 (never streamed). Double: the W records as 18 pairs of scalars,
  /// each lane of a pair one in-lane shuffle of two component registers, stored by 128-bit
  /// halves (the record boundaries fall inside pairs, so no scalar is stored on its own).
  /// Float: scalars 0..7 of each record by two in-lane 4 x 4 transposes and 128-bit stores,
  /// the ninth scalar of each record on its own. No store leaves the W records. The 128-bit
  /// halves avoid every cross-lane shuffle: on AMD Zen 1, which splits 256-bit operations, a
  /// vperm2f128 is 8 micro-ops, and quat -> matrix f64 ran 12 % faster this way
  /// (docs/benchmarks.md, eighth pass); on Zen 3, 256-bit stores of the same pairs joined by
  /// vperm2f128 measured 10 % slower than the 128-bit halves (tenth pass).
  template <bool Stream = false>
  QUATREGION_BATCH_ALWAYS_INLINE static void store9(const V (&in)[9], T* dst) noexcept {
    static_assert(!Stream, "store9 is never streamed");
    if constexpr (sizeof(T) == 8) {
      // The 4 records are 36 contiguous scalars, 18 pairs at even offsets: records 0 and 2
      // (low and high lane) start on a pair, records 1 and 3 one scalar into one, and the
      // pair at 8 joins record 0's ninth scalar to record 1's first. Each pair of a lane is
      // one in-lane shuffle of two component registers: 9 shuffles, 18 stores, and on a
      // 16-byte aligned output no store splits a cache line.
      const __m256d c[9] = {in[0], in[1], in[2], in[3], in[4], in[5], in[6], in[7], in[8]};
      const __m256d p[9] = {_mm256_unpacklo_pd(c[0], c[1]),        _mm256_unpacklo_pd(c[2], c[3]),
                            _mm256_unpacklo_pd(c[4], c[5]),        _mm256_unpacklo_pd(c[6], c[7]),
                            _mm256_shuffle_pd(c[8], c[0], 0b1010), _mm256_unpackhi_pd(c[1], c[2]),
                            _mm256_unpackhi_pd(c[3], c[4]),        _mm256_unpackhi_pd(c[5], c[6]),
                            _mm256_unpackhi_pd(c[7], c[8])};
      for (std::size_t k = 0; k < 9; ++k) {
        st_low(dst + 2 * k, p[k]);
      }
      for (std::size_t k = 0; k < 9; ++k) {
        st_high(dst + 18 + 2 * k, p[k]);
      }
    } else {
      alignas(32) T ninth[W];
      in[8].store_aligned(ninth);
      __m256 r[4] = {in[0], in[1], in[2], in[3]};
      __m256 s[4] = {in[4], in[5], in[6], in[7]};
      transpose4(r);
      transpose4(s);
      for (std::size_t k = 0; k < 4; ++k) {
        st_pair(dst + 9 * k, dst + 9 * (k + 4), r[k]);
        st_pair(dst + 9 * k + 4, dst + 9 * (k + 4) + 4, s[k]);
      }
      for (std::size_t l = 0; l < W; ++l) {
        dst[9 * l + 8] = ninth[l];
      }
    }
  }
  /// Status bytes from the two masks' sign bits (regular 0, near_singular 1, singular 2).
  QUATREGION_BATCH_ALWAYS_INLINE static void status(const mask<T, A>& singular,
                                                    const mask<T, A>& near,
                                                    euler_status* dst) noexcept {
    static_assert(sizeof(euler_status) == 1);
    static constexpr std::array<std::uint32_t, 16> spread = [] {
      std::array<std::uint32_t, 16> a{};
      for (std::uint32_t b = 0; b < 16; ++b) {
        for (std::uint32_t l = 0; l < 4; ++l) {
          a[b] |= ((b >> l) & 1U) << (8 * l);
        }
      }
      return a;
    }();
    unsigned sb = 0;
    unsigned nb = 0;
    if constexpr (sizeof(T) == 8) {
      sb = static_cast<unsigned>(_mm256_movemask_pd(singular));
      nb = static_cast<unsigned>(_mm256_movemask_pd(near));
    } else {
      sb = static_cast<unsigned>(_mm256_movemask_ps(singular));
      nb = static_cast<unsigned>(_mm256_movemask_ps(near));
    }
    for (std::size_t h = 0; h < W / 4; ++h) {
      const std::uint32_t s4 = spread[(sb >> (4 * h)) & 15U];
      const std::uint32_t n4 = spread[(nb >> (4 * h)) & 15U];
      const std::uint32_t code = (s4 << 1) | (n4 & ~s4);
      std::memcpy(dst + 4 * h, &code, 4);
    }
  }
};
#endif

#if XSIMD_WITH_AVX512F
/// Index vectors of the AVX-512 two-source permutes (vpermt2pd/ps) that transpose W records
/// of 4 or 3 scalars to/from 4 or 3 registers: 8 permutes per 4 registers, 6 per 3.
template <class I, std::size_t W>
[[nodiscard]] constexpr std::array<I, W> aos_index(int kind, std::size_t k = 0) noexcept {
  std::array<I, W> r{};
  constexpr std::size_t H = W / 2;
  for (std::size_t l = 0; l < W; ++l) {
    std::size_t v = 0;
    switch (kind) {
      case 0:
        v = l < H ? 4 * l + k : 4 * (l - H) + 1 + k;
        break;  // 4 -> pairs (k = 0, 2)
      case 1:
        v = l < H ? l : W + l - H;
        break;  // low halves of 2 regs
      case 2:
        v = l < H ? H + l : W + l;
        break;   // high halves of 2 regs
      case 3: {  // pairs -> records
        const std::size_t e = k * (W / 4) + l / 4;
        const std::size_t c = l % 4;
        v = (c % 2 == 0 ? 0 : H) + (c < 2 ? 0 : W) + e;
        break;
      }
      case 4: {  // load3, component k, from registers 0 and 1
        const std::size_t pos = 3 * l + k;
        v = pos < 2 * W ? pos : 0;
        break;
      }
      case 5: {  // load3, component k, from register 2
        const std::size_t pos = 3 * l + k;
        v = pos < 2 * W ? 0 : pos - 2 * W;
        break;
      }
      case 6: {  // store3, register k, from components 0 and 1
        const std::size_t pos = k * W + l;
        v = (pos % 3 == 1 ? W : 0) + pos / 3;
        break;
      }
      default:
        v = (k * W + l) / 3;
        break;  // store3, register k, from component 2
    }
    r[l] = static_cast<I>(v);
  }
  return r;
}

/// Index vectors of one butterfly stage (distance d) of an 8-register transpose: register i
/// (bit d clear) takes lane l from itself if bit d of l is clear, else lane l ^ d of register
/// i | d; register i | d the mirror (`upper`).
template <class I, std::size_t W>
[[nodiscard]] constexpr std::array<I, W> transpose_index(std::size_t d, bool upper) noexcept {
  std::array<I, W> r{};
  for (std::size_t l = 0; l < W; ++l) {
    const bool bit = (l & d) != 0;
    const std::size_t v = upper ? (bit ? W + l : (l ^ d)) : (bit ? W + (l ^ d) : l);
    r[l] = static_cast<I>(v);
  }
  return r;
}

template <std::size_t W>
[[nodiscard]] constexpr unsigned aos_mask(int kind, std::size_t k) noexcept {
  unsigned m = 0;
  for (std::size_t l = 0; l < W; ++l) {
    const bool on = kind == 0 ? 3 * l + k >= 2 * W : (k * W + l) % 3 == 2;
    m |= on ? 1U << l : 0U;
  }
  return m;
}

template <class T, class A>
struct aos<T, A, std::enable_if_t<std::is_base_of_v<xsimd::avx512f, A>>> {
  static constexpr bool fast = true;
  static constexpr bool can_stream = true;
  static constexpr std::size_t W = 64 / sizeof(T);
  /// On the streaming (DRAM-sized) quat -> Euler path: prefetch the `Bytes` of input that one
  /// loop step reads, prefetch_ahead bytes ahead (measured, N = 1e6 f64: ~10.1 -> ~8.5 ns; the
  /// hardware prefetcher alone leaves the loads' latency exposed behind the long arithmetic
  /// of each step; for Euler -> quaternion it measured no better, so it is not used there).
  template <std::size_t Bytes>
  QUATREGION_BATCH_ALWAYS_INLINE static void prefetch(const T* p) noexcept {
    const char* c = reinterpret_cast<const char*>(p) + prefetch_ahead;
    for (std::size_t off = 0; off < Bytes; off += 64) {
      _mm_prefetch(c + off, _MM_HINT_T0);
    }
  }
  /// After non-temporal stores: order them before the caller's next loads/stores.
  static void fence(bool streamed) noexcept {
    if (streamed) {
      _mm_sfence();
    }
  }
  using I = std::conditional_t<sizeof(T) == 8, std::int64_t, std::int32_t>;
  using V = vec<T, A>;
  using R = typename V::register_type;           // __m512d or __m512
  using K = typename mask<T, A>::register_type;  // __mmask8 or __mmask16

  QUATREGION_BATCH_ALWAYS_INLINE static R p2(R a, __m512i i, R b) noexcept {
    if constexpr (sizeof(T) == 8) {
      return _mm512_permutex2var_pd(a, i, b);
    } else {
      return _mm512_permutex2var_ps(a, i, b);
    }
  }
  QUATREGION_BATCH_ALWAYS_INLINE static R p1(R src, unsigned k, __m512i i, R b) noexcept {
    if constexpr (sizeof(T) == 8) {
      return _mm512_mask_permutexvar_pd(src, static_cast<K>(k), i, b);
    } else {
      return _mm512_mask_permutexvar_ps(src, static_cast<K>(k), i, b);
    }
  }
  QUATREGION_BATCH_ALWAYS_INLINE static R ld(const T* p) noexcept {
    if constexpr (sizeof(T) == 8) {
      return _mm512_loadu_pd(p);
    } else {
      return _mm512_loadu_ps(p);
    }
  }
  template <bool Stream>
  QUATREGION_BATCH_ALWAYS_INLINE static void st(T* p, R v) noexcept {
    if constexpr (Stream && sizeof(T) == 8) {
      _mm512_stream_pd(p, v);  // p is 64-byte aligned (stream_prologue)
    } else if constexpr (Stream) {
      _mm512_stream_ps(p, v);
    } else if constexpr (sizeof(T) == 8) {
      _mm512_storeu_pd(p, v);
    } else {
      _mm512_storeu_ps(p, v);
    }
  }
  template <int Kind, std::size_t Arg = 0>
  QUATREGION_BATCH_ALWAYS_INLINE static __m512i idx() noexcept {
    static constexpr std::array<I, W> t = aos_index<I, W>(Kind, Arg);
    return _mm512_loadu_si512(t.data());
  }

  QUATREGION_BATCH_ALWAYS_INLINE static void load4(const T* src, V (&out)[4]) noexcept {
    const R r0 = ld(src), r1 = ld(src + W), r2 = ld(src + 2 * W), r3 = ld(src + 3 * W);
    const __m512i ia = idx<0, 0>(), ib = idx<0, 2>(), lo = idx<1>(), hi = idx<2>();
    const R a01 = p2(r0, ia, r1), b01 = p2(r0, ib, r1);  // (c0 | c1), (c2 | c3) of 0..W/2-1
    const R a23 = p2(r2, ia, r3), b23 = p2(r2, ib, r3);
    out[0] = V(p2(a01, lo, a23));
    out[1] = V(p2(a01, hi, a23));
    out[2] = V(p2(b01, lo, b23));
    out[3] = V(p2(b01, hi, b23));
  }
  template <bool Stream = false>
  QUATREGION_BATCH_ALWAYS_INLINE static void store4(const V (&in)[4], T* dst) noexcept {
    const __m512i lo = idx<1>(), hi = idx<2>(), s0 = idx<3, 0>(), s1 = idx<3, 1>();
    const R a01 = p2(R(in[0]), lo, R(in[1])), a23 = p2(R(in[0]), hi, R(in[1]));
    const R b01 = p2(R(in[2]), lo, R(in[3])), b23 = p2(R(in[2]), hi, R(in[3]));
    st<Stream>(dst, p2(a01, s0, b01));
    st<Stream>(dst + W, p2(a01, s1, b01));
    st<Stream>(dst + 2 * W, p2(a23, s0, b23));
    st<Stream>(dst + 3 * W, p2(a23, s1, b23));
  }
  template <std::size_t C>
  QUATREGION_BATCH_ALWAYS_INLINE static R gather3(R r0, R r1, R r2) noexcept {
    return p1(p2(r0, idx<4, C>(), r1), aos_mask<W>(0, C), idx<5, C>(), r2);
  }
  QUATREGION_BATCH_ALWAYS_INLINE static void load3(const T* src, V (&out)[3]) noexcept {
    const R r0 = ld(src), r1 = ld(src + W), r2 = ld(src + 2 * W);
    out[0] = V(gather3<0>(r0, r1, r2));
    out[1] = V(gather3<1>(r0, r1, r2));
    out[2] = V(gather3<2>(r0, r1, r2));
  }
  template <std::size_t Kreg>
  QUATREGION_BATCH_ALWAYS_INLINE static R scatter3(R c0, R c1, R c2) noexcept {
    return p1(p2(c0, idx<6, Kreg>(), c1), aos_mask<W>(1, Kreg), idx<7, Kreg>(), c2);
  }
  template <bool Stream = false>
  QUATREGION_BATCH_ALWAYS_INLINE static void store3(const V (&in)[3], T* dst) noexcept {
    const R c0 = in[0], c1 = in[1], c2 = in[2];
    st<Stream>(dst, scatter3<0>(c0, c1, c2));
    st<Stream>(dst + W, scatter3<1>(c0, c1, c2));
    st<Stream>(dst + 2 * W, scatter3<2>(c0, c1, c2));
  }
  /// Butterfly transpose of 8 registers: after it, register i lane h*8 + m holds what
  /// register m held in lane h*8 + i (an 8x8 transpose per 8-lane group; index tables
  /// from transpose_index).
  QUATREGION_BATCH_ALWAYS_INLINE static void transpose8(R (&r)[8]) noexcept {
    stage<1>(r);
    stage<2>(r);
    stage<4>(r);
  }
  template <std::size_t D>
  QUATREGION_BATCH_ALWAYS_INLINE static void stage(R (&r)[8]) noexcept {
    static constexpr std::array<I, W> ta = transpose_index<I, W>(D, false);
    static constexpr std::array<I, W> tb = transpose_index<I, W>(D, true);
    const __m512i ia = _mm512_loadu_si512(ta.data());
    const __m512i ib = _mm512_loadu_si512(tb.data());
    for (std::size_t i = 0; i < 8; ++i) {
      if ((i & D) == 0) {
        const R a = r[i];
        const R b = r[i | D];
        r[i] = p2(a, ia, b);
        r[i | D] = p2(a, ib, b);
      }
    }
  }
  /// Lane offsets 9 k of the ninth scalar of each record (gather/scatter indices).
  QUATREGION_BATCH_ALWAYS_INLINE static __m512i ninth() noexcept {
    static constexpr std::array<I, W> t = [] {
      std::array<I, W> a{};
      for (std::size_t l = 0; l < W; ++l) {
        a[l] = static_cast<I>(9 * l);
      }
      return a;
    }();
    return _mm512_loadu_si512(t.data());
  }
  /// W records of 9 scalars (column-major matrices) -> 9 registers: scalars 0..7 of each
  /// record by unaligned loads and one transpose, the ninth by a gather.
  QUATREGION_BATCH_ALWAYS_INLINE static void load9(const T* src, V (&out)[9]) noexcept {
    R r[8];
    if constexpr (sizeof(T) == 8) {
      // Register 4a + b: record b's scalars 4a..4a+3 (low half), record 4 + b's (high half),
      // loaded as 256-bit halves (the insert from memory needs no shuffle port); then two
      // butterfly stages finish the transpose (16 shuffles instead of 24).
      for (std::size_t a = 0; a < 2; ++a) {
        for (std::size_t b = 0; b < 4; ++b) {
          r[4 * a + b] =
              _mm512_insertf64x4(_mm512_castpd256_pd512(_mm256_loadu_pd(src + 9 * b + 4 * a)),
                                 _mm256_loadu_pd(src + 9 * (b + 4) + 4 * a), 1);
        }
      }
      stage<1>(r);
      stage<2>(r);
      out[8] = V(_mm512_i64gather_pd(ninth(), src + 8, 8));
    } else {
      for (std::size_t k = 0; k < 8; ++k) {
        r[k] = _mm512_insertf32x8(_mm512_castps256_ps512(_mm256_loadu_ps(src + 9 * k)),
                                  _mm256_loadu_ps(src + 9 * (k + 8)), 1);
      }
      transpose8(r);
      out[8] = V(_mm512_i32gather_ps(ninth(), src + 8, 4));
    }
    for (std::size_t k = 0; k < 8; ++k) {
      out[k] = V(r[k]);
    }
  }
  /// The inverse of load9, never streamed (spans.hpp's quat2matrix says why). The shuffle
  /// port bounds this: the transpose stops at half-registers of 4 (double) or 8 (float)
  /// components, stored unaligned (the high half by an extract to memory, which needs no
  /// shuffle port), and the ninth component of record l goes by a one-lane masked store of
  /// its register at offset 8 (l + 1), where 9 l + 8 is: no shuffle and no scatter for it
  /// (measured, docs/benchmarks.md).
  template <bool Stream = false>
  QUATREGION_BATCH_ALWAYS_INLINE static void store9(const V (&in)[9], T* dst) noexcept {
    static_assert(!Stream, "store9 is never streamed");
    R r[8];
    for (std::size_t k = 0; k < 8; ++k) {
      r[k] = R(in[k]);
    }
    if constexpr (sizeof(T) == 8) {
      // Two butterfly stages: register 4a + b holds record b's scalars 4a..4a+3 (low half)
      // and record 4 + b's (high half), the layout load9 reads.
      stage<1>(r);
      stage<2>(r);
      for (std::size_t a = 0; a < 2; ++a) {
        for (std::size_t b = 0; b < 4; ++b) {
          _mm256_storeu_pd(dst + 9 * b + 4 * a, _mm512_castpd512_pd256(r[4 * a + b]));
          _mm256_storeu_pd(dst + 9 * (b + 4) + 4 * a, _mm512_extractf64x4_pd(r[4 * a + b], 1));
        }
      }
      for (std::size_t l = 0; l < W; ++l) {
        _mm512_mask_storeu_pd(dst + 8 * (l + 1), static_cast<K>(1U << l), R(in[8]));
      }
    } else {
      transpose8(r);
      for (std::size_t k = 0; k < 8; ++k) {
        _mm256_storeu_ps(dst + 9 * k, _mm512_castps512_ps256(r[k]));
        _mm256_storeu_ps(dst + 9 * (k + 8), _mm512_extractf32x8_ps(r[k], 1));
      }
      for (std::size_t l = 0; l < W; ++l) {
        _mm512_mask_storeu_ps(dst + 8 * (l + 1), static_cast<K>(1U << l), R(in[8]));
      }
    }
  }
  QUATREGION_BATCH_ALWAYS_INLINE static void status(const mask<T, A>& singular,
                                                    const mask<T, A>& near,
                                                    euler_status* dst) noexcept {
    static_assert(sizeof(euler_status) == 1);
    const K s = singular;
    const K n = near;
    if constexpr (sizeof(T) == 8) {
      __m512i c = _mm512_maskz_set1_epi64(n, 1);
      c = _mm512_mask_set1_epi64(c, s, 2);
      _mm_storel_epi64(reinterpret_cast<__m128i*>(dst), _mm512_cvtepi64_epi8(c));
    } else {
      __m512i c = _mm512_maskz_set1_epi32(n, 1);
      c = _mm512_mask_set1_epi32(c, s, 2);
      _mm_storeu_si128(reinterpret_cast<__m128i*>(dst), _mm512_cvtepi32_epi8(c));
    }
  }
};
#endif

}  // namespace quatregion::detail::simd
