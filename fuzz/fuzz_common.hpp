// Shared by the library's libFuzzer targets (fuzz/*_fuzzer.cpp): reading typed values from the
// fuzzer's bytes (raw IEEE bits, so every scale from subnormal to max, NaN and inf occur) and
// the invariant check, which traps so libFuzzer records the input.
#pragma once

#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstring>
#include <limits>
#include <quatregion/batch.hpp>
#include <quatregion/euler_angles.hpp>
#include <quatregion/euler_sequence.hpp>
#include <quatregion/quaternion.hpp>

namespace quatregion::fuzz {

/// Traps (a crash libFuzzer reports, with the input saved) unless ok.
inline void check(bool ok) {
  if (!ok) {
    __builtin_trap();
  }
}

/// Reads values front to back; past the end it yields zeros (so every input is usable).
class byte_reader {
 public:
  byte_reader(const std::uint8_t* data, std::size_t size) noexcept : p_(data), left_(size) {}

  std::uint8_t byte() noexcept {
    if (left_ == 0) {
      return 0;
    }
    --left_;
    return *p_++;
  }
  /// A value of T from its raw bits (any double, including subnormal, NaN and inf).
  template <class T>
  T raw() noexcept {
    unsigned char b[sizeof(T)] = {};
    const std::size_t k = left_ < sizeof(T) ? left_ : sizeof(T);
    std::memcpy(b, p_, k);
    p_ += k;
    left_ -= k;
    T v;
    std::memcpy(&v, b, sizeof(T));
    return v;
  }
  /// A finite value of T in [-1, 1] from 16 bits (for directions and perturbations).
  template <class T>
  T unit() noexcept {
    const unsigned hi = byte();
    const unsigned lo = byte();
    return static_cast<T>(static_cast<double>((hi << 8U) | lo) / 32767.5 - 1.0);
  }
  [[nodiscard]] std::size_t left() const noexcept { return left_; }

 private:
  const std::uint8_t* p_;
  std::size_t left_;
};

/// One of the 24 conventions from a byte.
inline euler_convention convention_from(std::uint8_t b) noexcept {
  return all_conventions[b % all_conventions.size()];
}

inline constexpr simd_level all_levels[] = {simd_level::automatic, simd_level::scalar,
                                            simd_level::sse2, simd_level::avx2, simd_level::avx512};

/// The documented rotation bound of the conversions (rad), as in tests/batch/api_test.cpp.
template <class T>
constexpr T rotation_bound() {
  return sizeof(T) == 8 ? T(1e-14) : T(4e-6F);
}

template <class T>
bool finite(const euler_angles<T>& e) noexcept {
  return std::isfinite(e.first) && std::isfinite(e.second) && std::isfinite(e.third);
}

/// The documented ranges of to_euler's angles.
template <class T>
bool in_range(const euler_angles<T>& e, euler_convention c) noexcept {
  constexpr T pi = std::numbers::pi_v<T>;
  const bool outer = e.first > -pi && e.first <= pi && e.third > -pi && e.third <= pi;
  const bool mid = c.tait_bryan() ? (e.second >= -pi / 2 && e.second <= pi / 2)
                                  : (e.second >= T(0) && e.second <= pi);
  return outer && mid;
}

/// The invariants of one to_euler result for q: invalid exactly for zero or non-finite q, with
/// zero angles and a NaN distance; otherwise finite angles in range that reproduce q.
template <class T>
void check_euler_result(const quaternion<T>& q, euler_convention c, const euler_result<T>& r) {
  const bool valid = is_finite(q) && (q.w != T(0) || q.x != T(0) || q.y != T(0) || q.z != T(0));
  if (!valid) {
    check(r.status == euler_status::invalid_input);
    check(r.angles == euler_angles<T>{});
    check(std::isnan(r.distance));
    return;
  }
  check(r.status != euler_status::invalid_input);
  check(finite(r.angles));
  check(in_range(r.angles, c));
  check(std::isfinite(r.distance) && r.distance >= T(0));
  check(rotation_distance(to_quaternion(r.angles, c), q) <= rotation_bound<T>());
}

/// The status rule of to_euler applied to a distance (default thresholds).
template <class T>
euler_status status_of(T distance) noexcept {
  const euler_options<T> opt{};
  if (distance <= opt.singular_threshold) {
    return euler_status::singular;
  }
  return distance < opt.near_threshold ? euler_status::near_singular : euler_status::regular;
}

/// How far (rad) a batch distance to the singularity may lie from the scalar path's: both are
/// accurate to a few eps in absolute terms (~1 ulp of the quaternion's components).
template <class T>
inline constexpr T distance_tolerance = T(8) * std::numeric_limits<T>::epsilon();

/// A batch result's status and distance against the scalar path's result `ref`, as
/// batch/api.hpp documents them: invalid exactly where ref is; the batch distance within
/// distance_tolerance of ref's and its status the rule applied to it; so the status differs
/// from ref's only where ref's distance lies within that tolerance of the threshold between
/// the two statuses (two evaluations, each accurate to a few eps, can then fall on either side).
template <class T>
void check_batch_status(euler_status st, T dist, const euler_result<T>& ref) {
  const T tol = distance_tolerance<T>;
  check((st == euler_status::invalid_input) == (ref.status == euler_status::invalid_input));
  if (!ref.ok()) {
    check(std::isnan(dist));
    return;
  }
  check(std::isfinite(dist) && dist >= T(0));
  check(std::fabs(dist - ref.distance) <= tol);
  check(st == status_of(dist));
  if (st != ref.status) {
    const euler_options<T> opt{};
    const bool at_singular = std::fabs(ref.distance - opt.singular_threshold) <= tol;
    const bool at_near = std::fabs(ref.distance - opt.near_threshold) <= tol;
    const bool lock_pair = (st == euler_status::singular) != (ref.status == euler_status::singular);
    check(lock_pair ? at_singular : at_near);
  }
}

}  // namespace quatregion::fuzz
