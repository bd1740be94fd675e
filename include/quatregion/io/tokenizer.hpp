/// @file io/tokenizer.hpp
/// Opt-in text input (not in the umbrella header): the ONE tokenizer for numbers and records
/// that every text input of quatregion uses: the CLI's records (src/cli/record_io.hpp) and the
/// maneuver files (io/maneuver_text.hpp). Status as data, never an exception.
///
/// Rules (docs/cli.md, "Input records"):
///  - A number is what std::from_chars reads in chars_format::general (decimal or scientific,
///    no hex, no leading blanks) with one optional leading '+': "+1" is 1, "+-1", "-+1", "--1"
///    and "" are not numbers. NaN and infinities are rejected (not_finite).
///  - Range: a value whose magnitude is above the largest double (1e309, "1" followed by 400
///    zeros and "e-1") is an error (out_of_range). A value below the smallest subnormal
///    (1e-400, "0." followed by 400 zeros and "1") is accepted and reads as zero with its sign,
///    as strtod rounds it; subnormals (1e-310) read exactly. The same in every input.
///  - Fields are separated by commas and/or blanks (space and tab only); blanks around a comma
///    are allowed; two commas in a row, or a comma at the start or the end, leave an empty field,
///    which is an error.
///  - A line holding a NUL or another control byte (tab excepted) is binary data, not a record.
///  - A UTF-8 byte order mark is skipped at the start of the input only (strip_bom), and a
///    trailing '\r' (CRLF line ends) is removed from each line (strip_cr).
///  - Text echoed in a message goes through `escape`: printable ASCII as is, every other byte
///    as \xNN, so input cannot garble a terminal.
#pragma once

#include <charconv>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <string>
#include <string_view>
#include <system_error>

namespace quatregion::io {

/// Why a token or a record was rejected.
enum class token_status : std::uint8_t {
  ok,
  empty_field,   ///< two commas in a row, or a comma at the start or end
  not_a_number,  ///< a field std::from_chars does not read completely
  not_finite,    ///< nan / inf
  out_of_range,  ///< above the largest double (1e400)
  too_few,       ///< fewer fields than expected
  too_many,      ///< more fields than expected
  binary,        ///< a NUL byte or another control character: not a text line
};

/// A blank separates fields: space or tab (nothing else).
[[nodiscard]] constexpr bool is_blank(char c) noexcept {
  return c == ' ' || c == '\t';
}

/// True if s holds a NUL or another control byte (tab excepted, DEL included).
[[nodiscard]] constexpr bool has_control_byte(std::string_view s) noexcept {
  for (const char c : s) {
    const auto u = static_cast<unsigned char>(c);
    if ((u < 0x20 && c != '\t') || u == 0x7f) {
      return true;
    }
  }
  return false;
}

/// The UTF-8 byte order mark, skipped at the start of an input.
inline constexpr std::string_view utf8_bom = "\xEF\xBB\xBF";

/// s without a leading byte order mark.
[[nodiscard]] constexpr std::string_view strip_bom(std::string_view s) noexcept {
  return s.substr(0, 3) == utf8_bom ? s.substr(3) : s;
}

/// s without one trailing '\r' (CRLF line ends).
[[nodiscard]] constexpr std::string_view strip_cr(std::string_view s) noexcept {
  return !s.empty() && s.back() == '\r' ? s.substr(0, s.size() - 1) : s;
}

namespace detail {

/// For a token that std::from_chars read completely but reported out of range: true if its
/// magnitude is above the doubles (overflow), false if below them (underflow). The decimal
/// exponent of the first significant digit decides (its sign is never in doubt: a range error
/// needs a magnitude beyond 1e308 or below 1e-323).
[[nodiscard]] constexpr bool overflows(std::string_view tok) noexcept {
  std::size_t i = 0;
  if (i < tok.size() && (tok[i] == '-' || tok[i] == '+')) {
    ++i;
  }
  long long mag = 0;
  bool found = false;
  long long int_digits = 0;
  long long frac_zeros = 0;
  for (; i < tok.size() && tok[i] >= '0' && tok[i] <= '9'; ++i) {
    if (found || tok[i] != '0') {
      found = true;
      int_digits = int_digits < 1000000000LL ? int_digits + 1 : int_digits;
    }
  }
  if (i < tok.size() && tok[i] == '.') {
    for (++i; i < tok.size() && tok[i] >= '0' && tok[i] <= '9'; ++i) {
      if (!found) {
        if (tok[i] == '0') {
          frac_zeros = frac_zeros < 1000000000LL ? frac_zeros + 1 : frac_zeros;
        } else {
          found = true;
        }
      }
    }
  }
  mag = int_digits > 0 ? int_digits - 1 : -(frac_zeros + 1);
  long long exp = 0;
  if (i < tok.size() && (tok[i] == 'e' || tok[i] == 'E')) {
    ++i;
    bool neg = false;
    if (i < tok.size() && (tok[i] == '-' || tok[i] == '+')) {
      neg = tok[i] == '-';
      ++i;
    }
    for (; i < tok.size() && tok[i] >= '0' && tok[i] <= '9'; ++i) {
      exp = exp < 1000000000LL ? exp * 10 + (tok[i] - '0') : exp;
    }
    exp = neg ? -exp : exp;
  }
  return mag + exp > 0;
}

}  // namespace detail

/// Reads one whole token as a number (rules in the file comment). On ok, `out` holds it.
[[nodiscard]] inline token_status parse_number(std::string_view tok, double& out) noexcept {
  const char* first = tok.data();
  const char* const last = tok.data() + tok.size();
  if (first != last && *first == '+') {
    ++first;
    if (first != last && (*first == '-' || *first == '+')) {
      return token_status::not_a_number;
    }
  }
  if (first == last) {
    return token_status::not_a_number;
  }
  double v = 0.0;
  const auto [ptr, ec] = std::from_chars(first, last, v, std::chars_format::general);
  if (ptr != last) {
    return token_status::not_a_number;
  }
  if (ec == std::errc::result_out_of_range) {
    const std::string_view body(first, static_cast<std::size_t>(last - first));
    if (detail::overflows(body)) {
      return token_status::out_of_range;
    }
    out = *first == '-' ? -0.0 : 0.0;  // below the smallest subnormal: rounds to zero
    return token_status::ok;
  }
  if (ec != std::errc{}) {
    return token_status::not_a_number;
  }
  if (!std::isfinite(v)) {
    return token_status::not_finite;
  }
  out = v;
  return token_status::ok;
}

/// The exact remainder of the DECIMAL number `tok` modulo 360 (sign kept, like std::fmod),
/// rounded once to a double: for angles in degrees written beyond the exact integers of a
/// double (|a| >= 2^53), where fmod of the parsed double would reduce the rounded value
/// instead of the one written ("415065367400364240076800" is 0 mod 360; its double is 152).
/// @pre parse_number(tok) is ok. @return the reduced value in (-360, 360).
[[nodiscard]] inline double reduce_degrees(std::string_view tok) noexcept {
  std::size_t i = 0;
  bool neg = false;
  if (i < tok.size() && (tok[i] == '+' || tok[i] == '-')) {
    neg = tok[i] == '-';
    ++i;
  }
  // Digits of the mantissa (as one integer D) and the decimal exponent E: value = D * 10^E.
  const std::size_t int_begin = i;
  while (i < tok.size() && tok[i] >= '0' && tok[i] <= '9') {
    ++i;
  }
  const std::string_view int_digits = tok.substr(int_begin, i - int_begin);
  std::string_view frac_digits{};
  if (i < tok.size() && tok[i] == '.') {
    const std::size_t f0 = ++i;
    while (i < tok.size() && tok[i] >= '0' && tok[i] <= '9') {
      ++i;
    }
    frac_digits = tok.substr(f0, i - f0);
  }
  long long exp = 0;
  if (i < tok.size() && (tok[i] == 'e' || tok[i] == 'E')) {
    ++i;
    bool eneg = false;
    if (i < tok.size() && (tok[i] == '+' || tok[i] == '-')) {
      eneg = tok[i] == '-';
      ++i;
    }
    for (; i < tok.size() && tok[i] >= '0' && tok[i] <= '9'; ++i) {
      exp = exp < 100000000LL ? exp * 10 + (tok[i] - '0') : exp;
    }
    exp = eneg ? -exp : exp;
  }
  const long long n_digits = static_cast<long long>(int_digits.size() + frac_digits.size());
  const long long e = exp - static_cast<long long>(frac_digits.size());
  auto digit = [&](long long k) -> int {  // k-th digit of D, 0-based from the left
    const auto uk = static_cast<std::size_t>(k);
    return uk < int_digits.size() ? int_digits[uk] - '0'
                                  : frac_digits[uk - int_digits.size()] - '0';
  };
  // The integer part of D * 10^E modulo 360, digit by digit.
  const long long int_count = n_digits + e;  // digits left of the point (D * 10^E)
  unsigned r = 0;
  for (long long k = 0; k < int_count && k < n_digits; ++k) {
    r = (r * 10U + static_cast<unsigned>(digit(k))) % 360U;
  }
  for (long long k = n_digits; k < int_count; ++k) {  // trailing zeros of a positive exponent
    r = (r * 10U) % 360U;
  }
  // The fraction: the digits right of the point, read once by from_chars.
  double frac = 0.0;
  if (e < 0) {
    std::string f = "0.";
    const long long first = int_count;  // may be negative: leading zeros after the point
    for (long long k = first; k < 0; ++k) {
      f += '0';
      if (f.size() > 800) {
        break;  // far below the last bit of the result
      }
    }
    for (long long k = first < 0 ? 0 : first; k < n_digits && f.size() < 800; ++k) {
      f += static_cast<char>('0' + digit(k));
    }
    static_cast<void>(std::from_chars(f.data(), f.data() + f.size(), frac));
  }
  const double v = static_cast<double>(r) + frac;
  const double reduced = v >= 360.0 ? v - 360.0 : v;
  return neg ? -reduced : reduced;
}

/// An angle field in degrees as a double reduced modulo 360: fmod(v, 360) of the parsed v
/// (exact), or, for |v| >= 2^53, reduce_degrees of the text as written.
[[nodiscard]] inline double reduced_degrees(std::string_view tok, double v) noexcept {
  return std::fabs(v) >= 9007199254740992.0 ? reduce_degrees(tok) : std::fmod(v, 360.0);
}

/// The outcome of parse_record / split_fields: `field` is 1-based (0 when the whole line is at
/// fault), `token` the offending text, `found` the number of fields seen.
struct record_result {
  token_status status{token_status::ok};
  std::size_t field{0};
  std::string_view token{};
  std::size_t found{0};
  [[nodiscard]] constexpr bool ok() const noexcept { return status == token_status::ok; }
};

/// Splits a line into at most `max` fields (comma and/or blank separated) without reading
/// them: out[0..found). Errors: empty_field, too_many (found counts all fields), binary.
/// The line has no newline and no trailing '\r'.
[[nodiscard]] inline record_result split_fields(std::string_view line, std::string_view* out,
                                                std::size_t max) noexcept {
  record_result r;
  if (has_control_byte(line)) {
    r.status = token_status::binary;
    return r;
  }
  std::size_t i = 0;
  const std::size_t n = line.size();
  std::size_t field = 0;
  bool after_comma = false;
  while (true) {
    while (i < n && is_blank(line[i])) {
      ++i;
    }
    if (i == n) {
      if (after_comma) {
        r.status = token_status::empty_field;
        r.field = field + 1;
        return r;
      }
      break;
    }
    if (line[i] == ',') {
      r.status = token_status::empty_field;
      r.field = field + 1;
      return r;
    }
    const std::size_t start = i;
    while (i < n && line[i] != ',' && !is_blank(line[i])) {
      ++i;
    }
    ++field;
    if (field <= max) {
      out[field - 1] = line.substr(start, i - start);
    } else if (r.status == token_status::ok) {
      r.status = token_status::too_many;
      r.field = field;
      r.token = line.substr(start, i - start);
    }
    while (i < n && is_blank(line[i])) {
      ++i;
    }
    after_comma = false;
    if (i < n && line[i] == ',') {
      ++i;
      after_comma = true;
    }
  }
  r.found = field;
  return r;
}

/// parse_record's default number reader: std::from_chars in chars_format::general.
struct from_chars_reader {
  std::from_chars_result operator()(const char* first, const char* last, double& v) const noexcept {
    return std::from_chars(first, last, v, std::chars_format::general);
  }
};

/// Splits `line` into exactly `expected` numbers written to out[0..expected) (the record
/// rules of the file comment). The line has no newline and no trailing '\r'. A rejected line
/// that holds a control byte anywhere is reported as token_status::binary (field 0).
///
/// `read` reads the number at the start of a field, as from_chars_reader does. A faster one
/// may be given (the CLI's, src/cli/fast_number.hpp), on one condition: whenever it reports
/// success, its pointer and value are std::from_chars's; it may fail on anything it does not
/// handle, and such a field is read again by parse_number.
template <class Reader = from_chars_reader>
[[nodiscard]] inline record_result parse_record(std::string_view line, std::size_t expected,
                                                double* out, const Reader& read = {}) noexcept {
  record_result r;
  const char* p = line.data();
  const char* const e = line.data() + line.size();
  std::size_t field = 0;
  bool after_comma = false;
  auto token_end = [e](const char* q) noexcept {
    while (q != e && *q != ',' && !is_blank(*q)) {
      ++q;
    }
    return q;
  };
  auto fail = [&](record_result bad) noexcept {
    if (bad.status != token_status::binary && has_control_byte(line)) {
      return record_result{token_status::binary, 0, {}, 0};
    }
    return bad;
  };
  while (true) {
    while (p != e && is_blank(*p)) {
      ++p;
    }
    if (p == e) {
      if (after_comma) {
        return fail({token_status::empty_field, field + 1, {}, field});
      }
      break;
    }
    if (*p == ',') {
      return fail({token_status::empty_field, field + 1, {}, field});
    }
    const char* const start = p;
    ++field;
    if (field > expected) {
      // Count the rest for the message, without reading it.
      std::size_t total = field;
      bool in_tok = true;
      for (const char* q = p; q != e; ++q) {
        const bool sep = *q == ',' || is_blank(*q);
        if (!sep && !in_tok) {
          ++total;
        }
        in_tok = !sep;
      }
      return fail({token_status::too_many, field,
                   std::string_view(start, static_cast<std::size_t>(token_end(start) - start)),
                   total});
    }
    // Fast path: the reader finds the end of the number itself; anything unusual (a '+',
    // a range error, trailing text) goes through parse_number on the whole token.
    double& v = out[field - 1];
    const auto [ptr, ec] = read(p, e, v);
    const bool at_sep = ptr == e || *ptr == ',' || is_blank(*ptr);
    if (ec != std::errc{} || !at_sep || !std::isfinite(v)) {
      const char* end = token_end(start);
      const std::string_view tok(start, static_cast<std::size_t>(end - start));
      const token_status s = has_control_byte(tok) ? token_status::binary : parse_number(tok, v);
      if (s != token_status::ok) {
        return fail({s, s == token_status::binary ? 0 : field, tok, field});
      }
      p = end;
    } else {
      p = ptr;
    }
    while (p != e && is_blank(*p)) {
      ++p;
    }
    after_comma = false;
    if (p != e && *p == ',') {
      ++p;
      after_comma = true;
    }
  }
  if (field < expected) {
    return fail({token_status::too_few, field + 1, {}, field});
  }
  r.found = field;
  return r;
}

/// Text of input as it may be shown in a message: printable ASCII (0x20-0x7e) as is, every
/// other byte as \xNN (lower-case hex); at most `max_bytes` input bytes, then "...".
[[nodiscard]] inline std::string escape(std::string_view s, std::size_t max_bytes = 40) {
  static constexpr char hex[] = "0123456789abcdef";
  std::string out;
  const std::size_t n = s.size() < max_bytes ? s.size() : max_bytes;
  out.reserve(n + 8);
  for (std::size_t i = 0; i < n; ++i) {
    const auto u = static_cast<unsigned char>(s[i]);
    if (u >= 0x20 && u < 0x7f) {
      out += s[i];
    } else {
      out += "\\x";
      out += hex[u >> 4];
      out += hex[u & 15];
    }
  }
  if (s.size() > n) {
    out += "...";
  }
  return out;
}

/// The reason in words, e.g. "is not a number" (for messages that quote the token before it).
[[nodiscard]] constexpr std::string_view reason(token_status s) noexcept {
  switch (s) {
    case token_status::ok:
      return "ok";
    case token_status::empty_field:
      return "empty field (two separators in a row)";
    case token_status::not_a_number:
      return "is not a number";
    case token_status::not_finite:
      return "is not a finite number (NaN and infinity are not accepted)";
    case token_status::out_of_range:
      return "is out of the range of a double";
    case token_status::too_few:
      return "too few fields";
    case token_status::too_many:
      return "too many fields";
    case token_status::binary:
      return "binary data (a NUL or control byte): not a text record";
  }
  return "unknown error";
}

}  // namespace quatregion::io
