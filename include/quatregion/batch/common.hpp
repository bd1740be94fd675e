/// @file batch/common.hpp
/// Types shared by the batch API, its SIMD kernels and the compiled dispatch component.
/// IWYU pragma: private, include <quatregion/batch.hpp>
#pragma once

#include <cstddef>
#include <cstdint>
#include <quatregion/euler_angles.hpp>
#include <quatregion/euler_sequence.hpp>
#include <quatregion/quaternion.hpp>

namespace quatregion {

/// Instruction-set level of a batch conversion. `automatic` picks the best one the CPU and
/// the build allow; naming a level forces it (or the best available below it).
enum class simd_level : std::uint8_t {
  automatic,
  scalar,  ///< the scalar functions of euler_angles.hpp / rotation_matrix.hpp in a loop
  sse2,    ///< 128-bit (the x86-64 baseline)
  avx2,    ///< 256-bit AVX2 + FMA
  avx512,  ///< 512-bit AVX-512 F/CD/DQ/BW
};

}  // namespace quatregion

namespace quatregion::batch {

/// One quaternion stored scalar-last, (x, y, z, w): the layout of scipy's `Rotation.as_quat()`
/// (default `scalar_first=False`), ROS `geometry_msgs/Quaternion`, glm and Eigen's `coeffs()`.
/// The batch functions take and give spans of it directly: the kernels load and store this
/// order themselves, so no reordering copy is needed (an (N, 4) C-contiguous array of x, y, z,
/// w is a span of quaternion_xyzw<T>). The value meaning is the library's quaternion<T>:
/// Hamilton product, w the scalar part.
template <class T>
struct quaternion_xyzw {
  T x{0};
  T y{0};
  T z{0};
  T w{1};

  [[nodiscard]] static constexpr quaternion_xyzw from(const quaternion<T>& q) noexcept {
    return {q.x, q.y, q.z, q.w};
  }
  /// The same quaternion in the library's scalar-first type.
  [[nodiscard]] constexpr quaternion<T> wxyz() const noexcept {
    return quaternion<T>::wxyz(w, x, y, z);
  }
  [[nodiscard]] friend constexpr bool operator==(const quaternion_xyzw&,
                                                 const quaternion_xyzw&) noexcept = default;
};

using quaternion_xyzwd = quaternion_xyzw<double>;
using quaternion_xyzwf = quaternion_xyzw<float>;

static_assert(sizeof(quaternion_xyzw<double>) == 4 * sizeof(double));
static_assert(sizeof(quaternion_xyzw<float>) == 4 * sizeof(float));

}  // namespace quatregion::batch

namespace quatregion::detail {

/// Squared norms outside [norm_floor, norm_ceiling] (zero, NaN, infinite, tiny, huge input)
/// leave the SIMD path for the scalar one, which rescales exactly by a power of two. The
/// kernel multiplies two squared half-norms (sqrt(L H), ~ |q|^4), so the bounds keep that
/// product normal with room for a distance to the singularity down to ~eps: |q|^2 within
/// 1e+-100 for double and 1e+-8 for float.
template <class T>
inline constexpr T norm_floor = sizeof(T) == 4 ? T(1e-8F) : T(1e-100);
template <class T>
inline constexpr T norm_ceiling = sizeof(T) == 4 ? T(1e8F) : T(1e100);

/// Per-call constants of quaternion -> Euler (detail::euler_from_quaternion, hoisted).
struct euler_plan {
  int i, j, k;  ///< extrinsic axes; for symmetric sequences k is the third (free) axis
  bool symmetric;
  bool intrinsic;
  int sign;  ///< +1 even permutation (i, j, k), -1 odd
};

[[nodiscard]] constexpr euler_plan make_euler_plan(euler_convention conv) noexcept {
  const auto ax = extrinsic_axes(conv);
  euler_plan p{ax[0], ax[1], ax[2], ax[0] == ax[2], conv.intrinsic(), 0};
  if (p.symmetric) {
    p.k = 3 - p.i - p.j;
  }
  p.sign = ((p.i - p.j) * (p.j - p.k) * (p.k - p.i)) / 2;
  return p;
}

/// Per-call constants of Euler -> quaternion (to_quaternion: product_of_axes arguments).
struct axes_plan {
  int a0, a1, a2;  ///< axes of the product Q_a0 Q_a1 Q_a2
  bool reversed;   ///< extrinsic: the product takes the angles third, second, first
};

[[nodiscard]] constexpr axes_plan make_axes_plan(euler_convention conv) noexcept {
  const auto a = conv.axes();
  const int a0 = static_cast<int>(a[0]);
  const int a1 = static_cast<int>(a[1]);
  const int a2 = static_cast<int>(a[2]);
  if (conv.intrinsic()) {
    return {a0, a1, a2, false};
  }
  return {a2, a1, a0, true};
}

/// Order of the four scalars of a quaternion record: the library's (w, x, y, z) or
/// scalar-last (x, y, z, w) (batch::quaternion_xyzw). Index into batch_ops' per-layout entries.
enum class quat_order : std::uint8_t { wxyz = 0, xyzw = 1 };

/// The kernels of one instruction set, on raw interleaved records: quaternions as
/// (w, x, y, z) or (x, y, z, w) (entry [quat_order]), angles as (first, second, third),
/// matrices as 9 column-major scalars, vectors as 3 scalars.
template <class T>
struct batch_ops {
  /// @return non-zero if some lane needs the scalar path (see norm_floor)
  using quat2euler_fn = std::size_t (*)(const T* q, std::size_t n, const euler_plan& p,
                                        T singular_threshold, T near_threshold, T* angles,
                                        euler_status* status, T* distance) noexcept;
  using euler2quat_fn = void (*)(const T* angles, std::size_t n, const axes_plan& ap,
                                 T* q) noexcept;
  /// @return non-zero if some lane needs the scalar path (see norm_floor)
  using quat2matrix_fn = std::size_t (*)(const T* q, std::size_t n, T* m) noexcept;
  using matrix2quat_fn = void (*)(const T* m, std::size_t n, T* q) noexcept;
  quat2euler_fn quat2euler[2];
  euler2quat_fn euler2quat[2];
  void (*euler2euler)(const T* angles, std::size_t n, const axes_plan& from, const euler_plan& to,
                      T singular_threshold, T near_threshold, T* out, euler_status* status,
                      T* distance) noexcept;
  quat2matrix_fn quat2matrix[2];
  matrix2quat_fn matrix2quat[2];
  /// v'[i] = m v[i] for one column-major matrix m (rotation of many vectors by one rotation).
  void (*rotate_one)(const T* m, const T* v, std::size_t n, T* out) noexcept;
  /// v'[i] = rotate(q[i], v[i]) (q as (w, x, y, z)).
  /// @return non-zero if some element is outside the kernel's range (|q|^2 outside
  /// [norm_floor, norm_ceiling], |v|^2 above norm_ceiling or tiny but non-zero, NaN, inf)
  std::size_t (*rotate_each)(const T* q, const T* v, std::size_t n, T* out) noexcept;
  /// True where the matrix records are (de)interleaved in registers (AVX2, AVX-512); false
  /// (SSE2) means the compiler's own vectorisation of the scalar loop is faster for quat ->
  /// matrix, and simd_level::automatic runs that loop.
  bool fast_matrix;
};

#if defined(QUATREGION_BATCH_DISPATCH)
// Defined by the quatregion::batch component (cmake/batch.cmake): one TU per instruction set
// plus a dispatcher that asks the CPU (cpuid) once. nullptr: run the scalar loop.
[[nodiscard]] const batch_ops<float>* batch_dispatch_f32(simd_level level) noexcept;
[[nodiscard]] const batch_ops<double>* batch_dispatch_f64(simd_level level) noexcept;
/// The level that `level` resolves to on this CPU in this build.
[[nodiscard]] simd_level batch_dispatch_level(simd_level level) noexcept;
#endif

}  // namespace quatregion::detail
