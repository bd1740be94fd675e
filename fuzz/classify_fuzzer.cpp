// libFuzzer target: the 26-region classification (paper/region.hpp).
//
// Input: byte 0: bit 0 float, bits 1-7 a power-of-two shift; then x, y, z and a tolerance as
// raw IEEE bits. Invariants (trap):
//  - classify / classify_relative: non_finite exactly for a non-finite component or a NaN or
//    negative tolerance; zero_vector exactly when no component is outside the tolerance;
//    an `ok` result's sign pattern is the components' signs outside the tolerance, and its
//    region has that pattern;
//  - classify_relative with rel_tol 0 is the exact sign test (classify with tol 0);
//  - classify_relative is scale-invariant: v 2^k (exact, checked) gives the same result.
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <quatregion/paper/region.hpp>

#include "fuzz_common.hpp"

namespace {

using namespace quatregion;
using fuzz::check;

template <class T>
void check_result(const region_result& r, const vector3<T>& v, T tol) {
  if (!v.allFinite() || !(tol >= T(0))) {
    check(r.status == region_status::non_finite);
    return;
  }
  check(r.status != region_status::non_finite);
  const sign_pattern s{sign_with_tolerance(v.x(), tol), sign_with_tolerance(v.y(), tol),
                       sign_with_tolerance(v.z(), tol)};
  const bool zero = s == sign_pattern{0, 0, 0};
  check((r.status == region_status::zero_vector) == zero);
  if (r.ok()) {
    check(r.sign == s);
    check(signs(r.value) == s);
  }
}

template <class T>
void run(fuzz::byte_reader& in, int shift) {
  const T x = in.raw<T>();
  const T y = in.raw<T>();
  const T z = in.raw<T>();
  const T tol = in.raw<T>();
  const vector3<T> v(x, y, z);
  check_result(classify(v, tol), v, tol);
  const T rel = std::fabs(tol) <= T(1) ? std::fabs(tol) : T(1) / std::fabs(tol);
  const region_result rr = classify_relative(v, rel);
  if (!v.allFinite() || std::isnan(rel)) {
    check(rr.status == region_status::non_finite);
    return;
  }
  check(rr.status != region_status::non_finite);
  const region_result exact = classify_relative(v, T(0));
  const region_result ref0 = classify(v, T(0));
  check(exact.status == ref0.status && exact.sign == ref0.sign);
  // Scale invariance: only where the shift is exact both ways, and for tolerances whose
  // product with |v| stays a normal number (a subnormal product rounds differently per scale).
  const T rel_floor = std::ldexp(T(1), std::numeric_limits<T>::min_exponent + 100);
  const vector3<T> w(std::ldexp(x, shift), std::ldexp(y, shift), std::ldexp(z, shift));
  if (std::ldexp(w.x(), -shift) == x && std::ldexp(w.y(), -shift) == y &&
      std::ldexp(w.z(), -shift) == z && w.allFinite()) {
    // The tolerance classify_relative forms is rel times the norm of the (rescaled) vector:
    // that product, not rel alone, must stay normal at both scales.
    const T tv = rel * detail::rescaled(v).value.norm();
    const T tw = rel * detail::rescaled(w).value.norm();
    if (rel >= rel_floor && tv >= std::numeric_limits<T>::min() &&
        tw >= std::numeric_limits<T>::min()) {
      const region_result rw = classify_relative(w, rel);
      check(rw.status == rr.status);
      check(rw.sign == rr.sign);
    }
    const region_result ew = classify_relative(w, T(0));
    check(ew.status == exact.status && ew.sign == exact.sign);
  }
  // A non-zero vector is never the zero vector for a relative tolerance below 1/sqrt(3).
  if (v != vector3<T>::Zero() && rel < T(0.5)) {
    check(rr.status == region_status::ok);
  }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  fuzz::byte_reader in(data, size);
  const std::uint8_t head = in.byte();
  const int shift = static_cast<int>(head >> 1U) * 17 - 1079;  // -1079 .. 1080
  if ((head & 1U) != 0) {
    run<float>(in, shift / 8);
  } else {
    run<double>(in, shift);
  }
  return 0;
}
