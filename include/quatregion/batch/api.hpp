/// @file batch/api.hpp
/// Batch conversions over contiguous ranges at SIMD speed: quaternion <-> Euler (all 24
/// conventions), quaternion <-> matrix and Euler -> Euler, for float and double, on the
/// array-of-structs layout users have (spans of quaternion<T>, euler_angles<T>, matrix3<T>).
///
/// Meaning: element i of every output is what the scalar function of euler_angles.hpp /
/// rotation_matrix.hpp gives for element i (same ranges, same singularity rule and
/// thresholds, invalid input -> euler_status::invalid_input, zero angles, NaN distance);
/// the numbers agree to the scalar path's accuracy (double: angles within 4e-15 rad away
/// from singularities, rotation within 1e-14 rad everywhere; float: rotation within 2e-6 rad).
/// A status can differ from the scalar one only where the distance to the singularity lies
/// within a few eps (rad, absolute: the accuracy of either evaluation, ~1 ulp of the
/// quaternion's components) of a threshold; the batch's own distance output then agrees with
/// its status. (Euler -> Euler, float: 5.07e-7 rad through libm's sin/cos, 4.23e-7 through
/// the kernels', either side of the 4.77e-7 singular threshold; tests/batch/api_test.cpp.)
/// The kernels (batch/kernels/, xsimd 8.1) are the scalar algorithms without
/// branches: Bernardes-Viollet direct method with the gimbal-lock branch as selects, each
/// outer angle one atan2 of products (two in all) and the middle angle one arctangent, all
/// with the kernels' own one-division arctangent (~1 ulp); xsimd's sincos for Euler ->
/// quaternion; Shepperd/Markley for matrices. On AVX-512 records are (de)interleaved in
/// registers (two-source permutes) and outputs of >= 4 MiB are written with non-temporal
/// stores. Measured in docs/benchmarks.md.
///
/// How runtime dispatch works in a header-only library (measured, see docs/benchmarks.md):
///  xsimd 8.1 defines an architecture's kernels only in translation units compiled for it
///  (its headers test __AVX512F__ etc.), so GCC/clang `target` attributes cannot reach them.
///  Three modes, chosen at compile time:
///  1. Link the optional CMake target `quatregion::batch` (cmake/batch.cmake): it compiles the
///     kernels of this header once per instruction set (SSE2, AVX2+FMA, AVX-512) with the
///     matching -m flags plus a dispatcher that reads cpuid once; it defines
///     QUATREGION_BATCH_DISPATCH for its users. One binary then runs AVX-512, AVX2 or SSE2 as
///     the CPU allows. The kernels are templates on the xsimd architecture and call nothing
///     else that is inline, so no wide instruction leaks into baseline code via the linker.
///  2. Without it, if <xsimd/xsimd.hpp> is found (and QUATREGION_BATCH_NO_XSIMD is not
///     defined), the kernels are instantiated inline for the instruction set of the including
///     TU's own flags (e.g. -march=native): header-only, no runtime dispatch.
///  3. Otherwise every call runs the scalar functions in a loop.
///  `simd_level` forces a level per call (the best available at or below it is used), which
///  is how the tests cover every level. Rare lanes (zero, NaN, infinite, or squared norm
///  outside [1e-200, 1e200] in double, [1e-30, 1e30] in float) are recomputed by the scalar
///  path. Nothing relies on -ffast-math: the component is compiled without it, and NaN/inf
/// IWYU pragma: private, include <quatregion/batch.hpp>
#pragma once

#include <cstddef>
#include <quatregion/batch/common.hpp>
#include <quatregion/batch/driver.hpp>
#include <quatregion/batch/threads.hpp>
#include <quatregion/euler_angles.hpp>
#include <quatregion/euler_sequence.hpp>
#include <quatregion/quaternion.hpp>
#include <quatregion/rotation_matrix.hpp>
#include <span>
#include <string_view>

/// Batch conversions. Spans are contiguous arrays of the library's value types; outputs must
/// be as long as the input (status/distance may be empty: not written). Each function returns
/// the number of elements written. `level` forces an instruction set for testing or timing.
///
/// Scalar-last data: every function that takes or gives quaternions also has an overload on
/// spans of batch::quaternion_xyzw<T> (records (x, y, z, w), scipy's and ROS's order); the
/// kernels load and store that order directly, at the speed of the scalar-first overloads,
/// with identical results (the same numbers, only stored in the other order).
///   std::span<const batch::quaternion_xyzwd> q{reinterpret_cast<...>(numpy_data), n};
///   batch::to_euler(q, euler_convention::parse("xyz").value(), angles, status);
///
/// Threads (batch/threads.hpp): spans of at least parallel_min_elements are split over
/// num_threads() threads (batch::thread_limit per call, set_num_threads per process, else
/// QUATREGION_NUM_THREADS, else every core); results are bit-identical for every count.
namespace quatregion::batch {

static_assert(sizeof(quaterniond) == 4 * sizeof(double) &&
              sizeof(quaternionf) == 4 * sizeof(float));
static_assert(sizeof(euler_angles<double>) == 3 * sizeof(double));
static_assert(sizeof(euler_angles<float>) == 3 * sizeof(float));
static_assert(sizeof(matrix3<double>) == 9 * sizeof(double));
static_assert(sizeof(matrix3<float>) == 9 * sizeof(float));

/// The instruction set a call with `level` runs on this CPU, in this build.
[[nodiscard]] inline simd_level resolved_level(simd_level level = simd_level::automatic) noexcept {
#if defined(QUATREGION_BATCH_DISPATCH)
  return detail::batch_dispatch_level(level);
#elif defined(QUATREGION_BATCH_INLINE_XSIMD)
  return detail::batch_inline_level(level);
#else
  static_cast<void>(level);
  return simd_level::scalar;
#endif
}

/// Lower-case name of a level ("automatic", "scalar", "sse2", "avx2", "avx512").
[[nodiscard]] constexpr std::string_view to_string(simd_level l) noexcept {
  switch (l) {
    case simd_level::automatic:
      return "automatic";
    case simd_level::scalar:
      return "scalar";
    case simd_level::sse2:
      return "sse2";
    case simd_level::avx2:
      return "avx2";
    case simd_level::avx512:
      return "avx512";
  }
  return "unknown";
}

/// quaternion -> Euler for every element: angles[i] (and status[i], distance[i] if given) as
/// to_euler(q[i], conv, opt). Quaternions need not be unit.
inline std::size_t to_euler(std::span<const quaterniond> q, euler_convention conv,
                            std::span<euler_angles<double>> angles,
                            std::span<euler_status> status = {}, std::span<double> distance = {},
                            const euler_options<double>& opt = {},
                            simd_level level = simd_level::automatic) noexcept {
  return detail::batch_to_euler<double>(q, conv, angles, status, distance, opt, level);
}
/// float overload of to_euler.
inline std::size_t to_euler(std::span<const quaternionf> q, euler_convention conv,
                            std::span<euler_angles<float>> angles,
                            std::span<euler_status> status = {}, std::span<float> distance = {},
                            const euler_options<float>& opt = {},
                            simd_level level = simd_level::automatic) noexcept {
  return detail::batch_to_euler<float>(q, conv, angles, status, distance, opt, level);
}

/// quaternion -> Euler from scalar-last records (x, y, z, w); otherwise as to_euler above.
inline std::size_t to_euler(std::span<const quaternion_xyzwd> q, euler_convention conv,
                            std::span<euler_angles<double>> angles,
                            std::span<euler_status> status = {}, std::span<double> distance = {},
                            const euler_options<double>& opt = {},
                            simd_level level = simd_level::automatic) noexcept {
  return detail::batch_to_euler<double>(q, conv, angles, status, distance, opt, level);
}
/// float overload of the scalar-last to_euler.
inline std::size_t to_euler(std::span<const quaternion_xyzwf> q, euler_convention conv,
                            std::span<euler_angles<float>> angles,
                            std::span<euler_status> status = {}, std::span<float> distance = {},
                            const euler_options<float>& opt = {},
                            simd_level level = simd_level::automatic) noexcept {
  return detail::batch_to_euler<float>(q, conv, angles, status, distance, opt, level);
}

/// Euler -> quaternion for every element, as to_quaternion(e[i], conv) (w >= 0).
inline std::size_t to_quaternion(std::span<const euler_angles<double>> e, euler_convention conv,
                                 std::span<quaterniond> q,
                                 simd_level level = simd_level::automatic) noexcept {
  return detail::batch_to_quaternion<double>(e, conv, q, level);
}
/// float overload of Euler -> quaternion.
inline std::size_t to_quaternion(std::span<const euler_angles<float>> e, euler_convention conv,
                                 std::span<quaternionf> q,
                                 simd_level level = simd_level::automatic) noexcept {
  return detail::batch_to_quaternion<float>(e, conv, q, level);
}

/// Euler -> quaternion written as scalar-last records (x, y, z, w).
inline std::size_t to_quaternion(std::span<const euler_angles<double>> e, euler_convention conv,
                                 std::span<quaternion_xyzwd> q,
                                 simd_level level = simd_level::automatic) noexcept {
  return detail::batch_to_quaternion<double>(e, conv, q, level);
}
/// float overload of the scalar-last Euler -> quaternion.
inline std::size_t to_quaternion(std::span<const euler_angles<float>> e, euler_convention conv,
                                 std::span<quaternion_xyzwf> q,
                                 simd_level level = simd_level::automatic) noexcept {
  return detail::batch_to_quaternion<float>(e, conv, q, level);
}

/// Euler -> Euler between two conventions, as convert(e[i], from, to, opt).
inline std::size_t convert(std::span<const euler_angles<double>> e, euler_convention from,
                           euler_convention to, std::span<euler_angles<double>> out,
                           std::span<euler_status> status = {}, std::span<double> distance = {},
                           const euler_options<double>& opt = {},
                           simd_level level = simd_level::automatic) noexcept {
  return detail::batch_convert<double>(e, from, to, out, status, distance, opt, level);
}
/// float overload of Euler -> Euler.
inline std::size_t convert(std::span<const euler_angles<float>> e, euler_convention from,
                           euler_convention to, std::span<euler_angles<float>> out,
                           std::span<euler_status> status = {}, std::span<float> distance = {},
                           const euler_options<float>& opt = {},
                           simd_level level = simd_level::automatic) noexcept {
  return detail::batch_convert<float>(e, from, to, out, status, distance, opt, level);
}

/// quaternion -> active rotation matrix, as to_matrix(q[i]). @pre q[i] non-zero, finite.
inline std::size_t to_matrix(std::span<const quaterniond> q, std::span<matrix3<double>> m,
                             simd_level level = simd_level::automatic) noexcept {
  return detail::batch_to_matrix<double>(q, m, level);
}
/// float overload of quaternion -> matrix.
inline std::size_t to_matrix(std::span<const quaternionf> q, std::span<matrix3<float>> m,
                             simd_level level = simd_level::automatic) noexcept {
  return detail::batch_to_matrix<float>(q, m, level);
}

/// quaternion -> matrix from scalar-last records (x, y, z, w). @pre q[i] non-zero, finite.
inline std::size_t to_matrix(std::span<const quaternion_xyzwd> q, std::span<matrix3<double>> m,
                             simd_level level = simd_level::automatic) noexcept {
  return detail::batch_to_matrix<double>(q, m, level);
}
/// float overload of the scalar-last quaternion -> matrix.
inline std::size_t to_matrix(std::span<const quaternion_xyzwf> q, std::span<matrix3<float>> m,
                             simd_level level = simd_level::automatic) noexcept {
  return detail::batch_to_matrix<float>(q, m, level);
}

/// rotation matrix -> unit quaternion (w >= 0), as to_quaternion(m[i]). @pre rotations.
inline std::size_t to_quaternion(std::span<const matrix3<double>> m, std::span<quaterniond> q,
                                 simd_level level = simd_level::automatic) noexcept {
  return detail::batch_to_quaternion<double>(m, q, level);
}
/// float overload of matrix -> quaternion.
inline std::size_t to_quaternion(std::span<const matrix3<float>> m, std::span<quaternionf> q,
                                 simd_level level = simd_level::automatic) noexcept {
  return detail::batch_to_quaternion<float>(m, q, level);
}

/// matrix -> quaternion written as scalar-last records (x, y, z, w) (w >= 0). @pre rotations.
inline std::size_t to_quaternion(std::span<const matrix3<double>> m, std::span<quaternion_xyzwd> q,
                                 simd_level level = simd_level::automatic) noexcept {
  return detail::batch_to_quaternion<double>(m, q, level);
}
/// float overload of the scalar-last matrix -> quaternion.
inline std::size_t to_quaternion(std::span<const matrix3<float>> m, std::span<quaternion_xyzwf> q,
                                 simd_level level = simd_level::automatic) noexcept {
  return detail::batch_to_quaternion<float>(m, q, level);
}

/// Rotates every vector by one rotation: out[i] = rotate(q, v[i]) to rounding (the matrix of q
/// is built once, then out[i] = R v[i], Eq. 28). out may be v itself. @pre q non-zero, finite.
inline std::size_t rotate(const quaterniond& q, std::span<const vector3<double>> v,
                          std::span<vector3<double>> out,
                          simd_level level = simd_level::automatic) noexcept {
  return detail::batch_rotate<double>(q, v, out, level);
}
/// float overload of rotate by one rotation.
inline std::size_t rotate(const quaternionf& q, std::span<const vector3<float>> v,
                          std::span<vector3<float>> out,
                          simd_level level = simd_level::automatic) noexcept {
  return detail::batch_rotate<float>(q, v, out, level);
}
/// Rotates vector i by quaternion i: out[i] = rotate(q[i], v[i]) to rounding (norm-invariant,
/// Eq. 28). q and v as long as out; out may be v itself. @pre q[i] non-zero, finite.
inline std::size_t rotate(std::span<const quaterniond> q, std::span<const vector3<double>> v,
                          std::span<vector3<double>> out,
                          simd_level level = simd_level::automatic) noexcept {
  return detail::batch_rotate<double>(q, v, out, level);
}
/// float overload of rotate, vector i by quaternion i.
inline std::size_t rotate(std::span<const quaternionf> q, std::span<const vector3<float>> v,
                          std::span<vector3<float>> out,
                          simd_level level = simd_level::automatic) noexcept {
  return detail::batch_rotate<float>(q, v, out, level);
}

}  // namespace quatregion::batch
