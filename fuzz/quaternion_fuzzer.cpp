// libFuzzer target: quaternion -> Euler angles and rotation matrix (scalar and batch).
//
// Input: byte 0 picks the scalar type (bit 0: float) and the convention (bits 1-7); then
// quaternions as raw IEEE bits (4 x 8 or 4 x 4 bytes each, up to 9), so every scale from the
// smallest subnormal to the largest finite value, NaN and inf all occur. Invariants (trap):
//  - to_euler: invalid_input exactly for zero or non-finite q, with zero angles and NaN
//    distance; otherwise finite angles in the documented ranges that reproduce q within the
//    documented bound, for every finite non-zero scale;
//  - norm / normalized / to_matrix / rotate: finite for finite non-zero q (norm inf only when
//    the true norm exceeds the largest finite value), normalized is unit, the matrix is a
//    rotation equal to rotate() on the basis vectors;
//  - batch::to_euler and batch::to_matrix at every dispatch level agree with the scalar path
//    (distance within 8 eps, the same status except within 8 eps of a threshold; rotation and
//    matrix within the bound).
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <limits>
#include <quatregion/batch.hpp>
#include <quatregion/euler_angles.hpp>
#include <quatregion/quaternion.hpp>
#include <quatregion/rotation_matrix.hpp>
#include <vector>

#include "fuzz_common.hpp"

namespace {

using namespace quatregion;
using fuzz::check;

template <class T>
void check_scalar(const quaternion<T>& q, euler_convention c) {
  fuzz::check_euler_result(q, c, to_euler(q, c));
  const bool valid = is_finite(q) && (q.w != T(0) || q.x != T(0) || q.y != T(0) || q.z != T(0));
  if (!valid) {
    check(!try_normalized(q).has_value());
    return;
  }
  const T n = norm(q);
  check(n > T(0));
  if (std::isinf(n)) {
    // Only when the true norm is beyond T: the largest component is at least max / 2.
    const T m = std::fmax(std::fmax(std::fabs(q.w), std::fabs(q.x)),
                          std::fmax(std::fabs(q.y), std::fabs(q.z)));
    check(m >= std::numeric_limits<T>::max() / T(2));
  }
  const auto u = try_normalized(q);
  check(u.has_value());
  check(is_finite(*u));
  check(std::fabs(squared_norm(*u) - T(1)) <= T(8) * std::numeric_limits<T>::epsilon());
  const T tol = T(16) * std::numeric_limits<T>::epsilon();
  const matrix3<T> m = to_matrix(q);
  check(m.allFinite());
  check((m.transpose() * m - matrix3<T>::Identity()).cwiseAbs().maxCoeff() <= tol);
  check(m.determinant() > T(0));
  for (int i = 0; i < 3; ++i) {
    const vector3<T> e = vector3<T>::Unit(i);
    const vector3<T> r = rotate(q, e);
    check(r.allFinite());
    check((r - m.col(i)).cwiseAbs().maxCoeff() <= tol);
  }
  check(rotation_distance(q, *u) <= tol);
}

template <class T>
void check_batch(const std::vector<quaternion<T>>& q, euler_convention c) {
  const std::size_t n = q.size();
  std::vector<euler_result<T>> ref(n);
  for (std::size_t i = 0; i < n; ++i) {
    ref[i] = to_euler(q[i], c);
  }
  for (simd_level level : fuzz::all_levels) {
    std::vector<euler_angles<T>> out(n);
    std::vector<euler_status> st(n);
    std::vector<T> dist(n);
    check(batch::to_euler(q, c, out, st, dist, {}, level) == n);
    std::vector<matrix3<T>> m(n);
    check(batch::to_matrix(q, m, level) == n);
    for (std::size_t i = 0; i < n; ++i) {
      fuzz::check_batch_status(st[i], dist[i], ref[i]);
      euler_result<T> r;
      r.angles = out[i];
      r.status = st[i];
      r.distance = dist[i];
      fuzz::check_euler_result(q[i], c, r);
      if (ref[i].ok()) {
        check((m[i] - to_matrix(q[i])).cwiseAbs().maxCoeff() <= fuzz::rotation_bound<T>());
      }
    }
  }
}

template <class T>
void run(fuzz::byte_reader& in, euler_convention c) {
  std::vector<quaternion<T>> qs;
  while (in.left() > 0 && qs.size() < 9) {
    const T w = in.raw<T>();
    const T x = in.raw<T>();
    const T y = in.raw<T>();
    const T z = in.raw<T>();
    qs.push_back(quaternion<T>::wxyz(w, x, y, z));
  }
  for (const auto& q : qs) {
    check_scalar(q, c);
  }
  check_batch(qs, c);
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  fuzz::byte_reader in(data, size);
  const std::uint8_t head = in.byte();
  const euler_convention c = fuzz::convention_from(static_cast<std::uint8_t>(head >> 1U));
  if ((head & 1U) != 0) {
    run<float>(in, c);
  } else {
    run<double>(in, c);
  }
  return 0;
}
