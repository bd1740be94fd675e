// libFuzzer target: Euler angles -> quaternion / matrix, and Euler -> Euler (scalar and batch).
//
// Input: byte 0: scalar type (bit 0: float); byte 1 and 2: the two conventions; then angle
// triples as raw IEEE bits (any finite size, NaN, inf; up to 9 triples). Invariants (trap):
//  - to_quaternion of finite angles is unit, finite, w >= 0, and is the product of the three
//    single-axis rotations however large the angles (exact half angles, libm's exact
//    reduction): it rotates like to_matrix(angles);
//  - convert: invalid_input exactly for a non-finite angle; otherwise finite angles in range
//    reproducing the rotation;
//  - reduce_degrees: exact fmod (|r| < 360, same sign, a - r a multiple of 360 for moderate a);
//  - batch::to_quaternion and batch::convert at every level agree with the scalar path: the
//    same status, except where the scalar distance lies within 8 eps of a threshold (the
//    batch distance within 8 eps of the scalar one decides there, by the same rule).
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <limits>
#include <quatregion/batch.hpp>
#include <quatregion/constants.hpp>
#include <quatregion/euler_angles.hpp>
#include <quatregion/rotation_matrix.hpp>
#include <vector>

#include "fuzz_common.hpp"

namespace {

using namespace quatregion;
using fuzz::check;

template <class T>
void check_scalar(const euler_angles<T>& e, euler_convention from, euler_convention to) {
  const euler_result<T> r = convert(e, from, to);
  if (!fuzz::finite(e)) {
    check(r.status == euler_status::invalid_input);
    check(std::isnan(r.distance));
    return;
  }
  const T eps = std::numeric_limits<T>::epsilon();
  const quaternion<T> q = to_quaternion(e, from);
  check(is_finite(q));
  check(q.w >= T(0));
  check(std::fabs(squared_norm(q) - T(1)) <= T(8) * eps);
  const matrix3<T> m = to_matrix(e, from);
  check(m.allFinite());
  check((m - to_matrix(q)).cwiseAbs().maxCoeff() <= T(32) * eps);
  check(r.status != euler_status::invalid_input);
  check(fuzz::finite(r.angles));
  check(fuzz::in_range(r.angles, to));
  check(rotation_distance(to_quaternion(r.angles, to), q) <= fuzz::rotation_bound<T>());
  for (T a : {e.first, e.second, e.third}) {
    const T d = reduce_degrees(a);
    check(std::fabs(d) < T(360));
    check(d == T(0) || std::signbit(d) == std::signbit(a));
    if (std::fabs(a) < T(1e6F)) {
      check(std::fabs(std::remainder(a - d, T(360))) <= T(0));
    }
  }
}

template <class T>
void check_batch(const std::vector<euler_angles<T>>& e, euler_convention from,
                 euler_convention to) {
  const std::size_t n = e.size();
  for (simd_level level : fuzz::all_levels) {
    std::vector<quaternion<T>> q(n);
    check(batch::to_quaternion(e, from, q, level) == n);
    std::vector<euler_angles<T>> out(n);
    std::vector<euler_status> st(n);
    std::vector<T> dist(n);
    check(batch::convert(e, from, to, out, st, dist, {}, level) == n);
    for (std::size_t i = 0; i < n; ++i) {
      const euler_result<T> ref = convert(e[i], from, to);
      // Both paths go through a quaternion of the angles (libm's sin/cos here, xsimd's there),
      // each within a few eps, so the distance agrees to a few eps (absolute).
      fuzz::check_batch_status(st[i], dist[i], ref);
      if (!ref.ok()) {
        check(out[i] == euler_angles<T>{});
        continue;
      }
      const quaternion<T> qs = to_quaternion(e[i], from);
      check(is_finite(q[i]));
      check(rotation_distance(q[i], qs) <= fuzz::rotation_bound<T>());
      check(fuzz::finite(out[i]));
      check(fuzz::in_range(out[i], to));
      check(rotation_distance(to_quaternion(out[i], to), qs) <= T(4) * fuzz::rotation_bound<T>());
    }
  }
}

template <class T>
void run(fuzz::byte_reader& in, euler_convention from, euler_convention to) {
  std::vector<euler_angles<T>> es;
  while (in.left() > 0 && es.size() < 9) {
    const T a = in.raw<T>();
    const T b = in.raw<T>();
    const T c = in.raw<T>();
    es.push_back({a, b, c});
  }
  for (const auto& e : es) {
    check_scalar(e, from, to);
  }
  check_batch(es, from, to);
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  fuzz::byte_reader in(data, size);
  const std::uint8_t head = in.byte();
  const euler_convention from = fuzz::convention_from(in.byte());
  const euler_convention to = fuzz::convention_from(in.byte());
  if ((head & 1U) != 0) {
    run<float>(in, from, to);
  } else {
    run<double>(in, from, to);
  }
  return 0;
}
