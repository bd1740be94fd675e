/// @file shortest.hpp
/// The CLI's shortest round-trip printing of a double: the bytes of `std::to_chars(first,
/// last, v)` (no format, no precision), made faster where the Dragonbox library is found.
///
/// std::to_chars of libstdc++ 12 (Ryu) takes 60-90 ns per double on the development machines,
/// a third of the CPU time of a 10^6-row `quat2euler` (docs/benchmarks.md, CLI). Dragonbox
/// (Junekey Jeon's algorithm; Debian libdragonbox-dev 1.1.3, header only) gives the same
/// shortest digits in ~15 ns: the shortest decimal in the value's rounding interval, the one
/// closest to the value, ties to even. This file lays those digits out exactly as
/// std::to_chars does:
///  - fixed (%f style) or scientific (%e style: at least two exponent digits), whichever is
///    shorter, fixed on a tie;
///  - when the fixed form is an integer that needs padding zeros (|v| >= 10^digits), libstdc++
///    prints the exact integer instead of the padded digits (the closest string of that
///    length), so that case, rare, is left to std::to_chars itself.
/// src/cli/tests/shortest_test.cpp compares the two byte for byte on every kind of double.
/// Without Dragonbox (QUATREGION_CLI_DRAGONBOX undefined) this is std::to_chars.
#pragma once

#include <charconv>
#include <cstdint>
#include <cstring>

#if defined(QUATREGION_CLI_DRAGONBOX)
#include <dragonbox/dragonbox.h>

#include <bit>
#endif

namespace quatregion::cli {

#if defined(QUATREGION_CLI_DRAGONBOX)
namespace detail_shortest {

inline constexpr std::uint64_t pow10[20] = {1ULL,
                                            10ULL,
                                            100ULL,
                                            1000ULL,
                                            10000ULL,
                                            100000ULL,
                                            1000000ULL,
                                            10000000ULL,
                                            100000000ULL,
                                            1000000000ULL,
                                            10000000000ULL,
                                            100000000000ULL,
                                            1000000000000ULL,
                                            10000000000000ULL,
                                            100000000000000ULL,
                                            1000000000000000ULL,
                                            10000000000000000ULL,
                                            100000000000000000ULL,
                                            1000000000000000000ULL,
                                            10000000000000000000ULL};

/// Number of decimal digits of s >= 1 (branch-free: the digit count of a double's shortest
/// form varies from value to value, and a loop over it mispredicts).
[[nodiscard]] inline int digit_count(std::uint64_t s) noexcept {
  // floor(log10(2) * bit_width) is floor(log10(s)) or one more.
  const int t = (static_cast<int>(std::bit_width(s)) * 1233) >> 12;
  return t + 1 - (s < pow10[t] ? 1 : 0);
}

/// The 8 decimal digits of x < 10^8 (leading zeros included) as ASCII bytes in one register,
/// the first digit in the lowest byte: two 4-digit halves in 32-bit lanes, each split into
/// two 2-digit 16-bit lanes, each into two bytes, by multiply-and-shift divisions that stay
/// within their lanes (x * 10486 >> 20 is x / 100 for x < 10^4, x * 103 >> 10 is x / 10 for
/// x < 100; checked for every x). Built in registers and stored whole, the digits are never
/// read back from memory: a wide load of bytes just stored narrowly cannot be forwarded and
/// stalled the first version of this file for ~25 % of its time.
[[nodiscard]] inline std::uint64_t ascii8(std::uint32_t x) noexcept {
  const std::uint64_t a = (x / 10000) | (static_cast<std::uint64_t>(x % 10000) << 32);
  const std::uint64_t b = ((a * 10486) >> 20) & 0x0000007F0000007FULL;
  const std::uint64_t c = ((a - b * 100) << 16) | b;
  const std::uint64_t d = ((c * 103) >> 10) & 0x000F000F000F000FULL;
  return (((c - d * 10) << 8) | d) | 0x3030303030303030ULL;
}

inline void store8(char* p, std::uint64_t v) noexcept {
  std::memcpy(p, &v, 8);
}

}  // namespace detail_shortest
#endif

/// Writes the bytes std::to_chars(buf, buf + 32, v) writes and returns the end. `buf` needs
/// 48 bytes, all of which may be written (the text is the bytes before the returned end, at
/// most 24).
/// @pre v is finite.
inline char* shortest_chars(char* buf, double v) noexcept {
#if defined(QUATREGION_CLI_DRAGONBOX)
  namespace d = detail_shortest;
  if constexpr (std::endian::native != std::endian::little) {
    return std::to_chars(buf, buf + 32, v).ptr;  // ascii8's digit order is little-endian's
  }
  if (v == 0.0) {
    return std::to_chars(buf, buf + 32, v).ptr;  // "0" or "-0"
  }
  const auto r = jkj::dragonbox::to_decimal(v);
  const int n = d::digit_count(r.significand);  // 1..17
  const int e = r.exponent + n - 1;             // v = d.ddd x 10^e, n digits
  const int ae = e < 0 ? -e : e;
  const int sci_len = n + (n > 1 ? 1 : 0) + 2 + (ae < 100 ? 2 : 3);
  const int fix_len = e >= 0 ? (n > e + 1 ? n + 1 : e + 1) : 1 + (-e) + n;
  const bool fixed = fix_len <= sci_len;
  if (fixed && e >= 0 && n <= e + 1) {
    return std::to_chars(buf, buf + 32, v).ptr;  // an integer: the exact digits (above)
  }
  // The digits scaled to exactly 17 (trailing zeros past the n-th are never part of the
  // text): the first one, then digits 2..17 as two registers of 8 ASCII bytes.
  const std::uint64_t s17 = r.significand * d::pow10[17 - n];
  const std::uint64_t hi = s17 / 100000000U;  // digits 1..9
  const char first = static_cast<char>('0' + hi / 100000000U);
  const std::uint64_t a = d::ascii8(static_cast<std::uint32_t>(hi % 100000000U));
  const std::uint64_t b = d::ascii8(static_cast<std::uint32_t>(s17 % 100000000U));
  // The sign without a branch: half of the numbers of a typical output are negative.
  buf[0] = '-';
  char* p = buf + (r.is_negative ? 1 : 0);
  if (!fixed) {  // d[.ddd]e+XX
    p[0] = first;
    p[1] = '.';
    d::store8(p + 2, a);
    d::store8(p + 10, b);
    p += n > 1 ? n + 1 : 1;  // the 'e' goes over the '.' of a one-digit form
    p[0] = 'e';
    p[1] = e < 0 ? '-' : '+';
    p += 2;
    int x = ae;
    if (x >= 100) {
      *p++ = static_cast<char>('0' + x / 100);
      x %= 100;
    }
    p[0] = static_cast<char>('0' + x / 10);
    p[1] = static_cast<char>('0' + x % 10);
    return p + 2;
  }
  if (e >= 0) {  // ddd.ddd, with n > e + 1 here (so e <= 15)
    // All 17 digits from p, then the fraction (digits e + 2.. , bytes e.. of a:b) again one
    // place to the right, after the point: stores in this order, no load.
    p[0] = first;
    d::store8(p + 1, a);
    d::store8(p + 9, b);
    p[e + 1] = '.';
    // a:b shifted down by e bytes (only its first n - e - 1 <= 16 - e bytes are text).
    const int k = 8 * (e & 7);
    const std::uint64_t w0 = e < 8 ? a : b;
    const std::uint64_t w1 = e < 8 ? b : 0;
    d::store8(p + e + 2, k == 0 ? w0 : (w0 >> k) | (w1 << (64 - k)));
    d::store8(p + e + 10, w1 >> k);
    return p + n + 1;
  }
  // 0.000ddd: fixed only while -e <= 4 (then it is no longer than the scientific form)
  std::memcpy(p, "0.000", 5);
  p += 1 - e;
  p[0] = first;
  d::store8(p + 1, a);
  d::store8(p + 9, b);
  return p + n;
#else
  return std::to_chars(buf, buf + 32, v).ptr;
#endif
}

}  // namespace quatregion::cli
