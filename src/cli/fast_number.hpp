/// @file fast_number.hpp
/// The CLI's number reader for io::parse_record: the result of `std::from_chars(first, last,
/// v, chars_format::general)`, made faster for the form numpy writes.
///
/// `numpy.savetxt` writes every number as "%.18e": an optional '-', one digit, '.', 18 digits,
/// 'e', a sign and two exponent digits ("-5.351355752891954198e-01"). Those 19 significant
/// digits fit a 64-bit integer exactly, so the decimal value is w * 10^q with w and q known
/// exactly after a fixed-shape scan: two 8-byte words checked and converted by SWAR (no
/// loop over the digits, and the whole shape tested in one combined branch). Rounding w * 10^q to
/// the nearest double is the solved part, and it is left to the fast_float library (Debian
/// libfast-float-dev, header only): its `compute_float` (the Eisel-Lemire step that
/// `fast_float::from_chars` and libstdc++ 12's `std::from_chars` run on the same w and q) and
/// `to_float`. Where that step cannot decide (a value within an ulp fraction of a halfway
/// point: `power2 < 0`), and for every other shape, the token goes to std::from_chars itself.
///
/// The contract io::parse_record asks of a reader: whenever this reports success, pointer,
/// error code and value are std::from_chars's, bit for bit. That is checked in
/// src/cli/tests/fast_number_test.cpp (every exponent, random digits, halfway and boundary
/// cases, every near-miss shape) and by the record fuzzer (fuzz/record_fuzzer.cpp), which
/// compares the CLI's parse_record with the library's.
///
/// Without fast_float (QUATREGION_CLI_FAST_FLOAT undefined), or on a big-endian machine (the
/// SWAR words assume little-endian byte order), this is parse_record's default reader,
/// io::from_chars_reader (std::from_chars) itself.
#pragma once

#include <bit>
#include <charconv>
#include <cstdint>
#include <cstring>
#include <quatregion/io/tokenizer.hpp>
#include <system_error>

#if defined(QUATREGION_CLI_FAST_FLOAT)
#include <fast_float/fast_float.h>
#endif

namespace quatregion::cli {

#if defined(QUATREGION_CLI_FAST_FLOAT)
namespace detail_number {

/// The 8 bytes at p as a little-endian word.
[[nodiscard]] inline std::uint64_t word8(const char* p) noexcept {
  std::uint64_t v = 0;
  std::memcpy(&v, p, 8);
  return v;
}

/// 1 if all 8 bytes of the word are ASCII digits, else 0: each byte's high nibble is 3, and
/// adding 6 to each keeps it there (so its low nibble is at most 9). The shape tests return
/// 0 or 1 as `unsigned`, so that they combine with `&` without a branch each.
[[nodiscard]] inline unsigned all_digits(std::uint64_t v) noexcept {
  constexpr std::uint64_t high = 0xF0F0F0F0F0F0F0F0ULL;
  const std::uint64_t t = (v & high) | (((v + 0x0606060606060606ULL) & high) >> 4);
  return static_cast<unsigned>(t == 0x3333333333333333ULL);
}

/// The value of 8 ASCII digits, the first in the lowest byte: pairs, then fours, then the
/// whole, by multiply-and-shift.
[[nodiscard]] inline std::uint64_t digits8(std::uint64_t v) noexcept {
  v = ((v & 0x0F0F0F0F0F0F0F0FULL) * 2561) >> 8;
  v = ((v & 0x00FF00FF00FF00FFULL) * 6553601) >> 16;
  return ((v & 0x0000FFFF0000FFFFULL) * 42949672960001ULL) >> 32;
}

[[nodiscard]] constexpr unsigned is_digit(char c) noexcept {
  return static_cast<unsigned>(static_cast<unsigned char>(c - '0') < 10);
}

[[nodiscard]] constexpr unsigned is(char c, char a, char b) noexcept {
  return static_cast<unsigned>(c == a) | static_cast<unsigned>(c == b);
}

/// The "%.18e" token at [first, last): its end, with the value in v; nullptr if the bytes
/// there are not that shape (then v is unchanged). The shape must end at `last` or at a byte
/// that is not a digit, so that the token is exactly what std::from_chars would read.
[[nodiscard]] inline const char* read_e18(const char* first, const char* last, double& v) noexcept {
  const bool negative = first != last && *first == '-';
  const char* const s = first + (negative ? 1 : 0);
  constexpr std::ptrdiff_t size = 24;  // D . 18 digits e sign D D
  if (last - s < size) {
    return nullptr;
  }
  const std::uint64_t a = word8(s + 2);   // fraction digits 1-8
  const std::uint64_t b = word8(s + 10);  // fraction digits 9-16
  // One combined test, so that the common case takes one predictable branch.
  const unsigned shape = is_digit(s[0]) & is(s[1], '.', '.') & all_digits(a) & all_digits(b) &
                         is_digit(s[18]) & is_digit(s[19]) & is(s[20], 'e', 'E') &
                         is(s[21], '-', '+') & is_digit(s[22]) & is_digit(s[23]) &
                         (last - s == size ? 1U : is_digit(s[size]) ^ 1U);
  if (shape == 0) {
    return nullptr;
  }
  // 19 digits are below 10^19 < 2^64: w is the exact decimal significand.
  const std::uint64_t w = static_cast<std::uint64_t>(s[0] - '0') * 1000000000000000000ULL +
                          digits8(a) * 10000000000ULL + digits8(b) * 100ULL +
                          static_cast<std::uint64_t>(s[18] - '0') * 10 +
                          static_cast<std::uint64_t>(s[19] - '0');
  const int e = (s[22] - '0') * 10 + (s[23] - '0');
  const std::int64_t q = (s[21] == '-' ? -e : e) - 18;
  // |value| lies in [1e-117, 1e100): never out of a double's range, never subnormal.
  using format = fast_float::binary_format<double>;
  const fast_float::adjusted_mantissa am = fast_float::compute_float<format>(q, w);
  if (am.power2 < 0) {  // undecided by the 128-bit product: the full algorithm decides
    return nullptr;
  }
  fast_float::to_float(negative, am, v);
  return s + size;
}

}  // namespace detail_number
#endif

/// The CLI's reader for io::parse_record (the contract in the file comment).
struct number_reader {
  std::from_chars_result operator()(const char* first, const char* last, double& v) const noexcept {
#if defined(QUATREGION_CLI_FAST_FLOAT)
    if constexpr (std::endian::native == std::endian::little) {
      if (const char* end = detail_number::read_e18(first, last, v)) {
        return {end, std::errc{}};
      }
    }
#endif
    return io::from_chars_reader{}(first, last, v);
  }
};

}  // namespace quatregion::cli
