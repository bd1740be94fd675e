// Tests for src/cli/fast_number.hpp: the CLI's number reader gives std::from_chars's result
// (pointer, error code and the value's bits) on every input, and takes its fast path on
// numpy's "%.18e" form. The reference is the toolchain's std::from_chars; the "%.18e" text
// of random doubles comes from glibc's printf, which prints exact digits. Covered: every
// exponent with random digits, both signs and both 'e's; the neighbours of halfway points
// (where the fast step may give up); zeros, the largest and smallest values of the form;
// the values where the fast step gives up; every near-miss shape (a byte changed at each
// position, one digit more or less, three exponent digits, a token cut short at the end of
// the line); and whole records against the library's own tokenizer.
#include "fast_number.hpp"

#include <charconv>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <quatregion/io/tokenizer.hpp>
#include <random>
#include <string>
#include <string_view>

#include "record_io.hpp"
#include "support/catch.hpp"
#include "support/random.hpp"

using quatregion::cli::number_reader;

namespace {

std::uint64_t bits(double v) {
  std::uint64_t b = 0;
  std::memcpy(&b, &v, sizeof b);
  return b;
}

/// Reads text[0, len) both ways and counts the disagreements (the first ten reported). Bytes
/// of `text` past `len` are outside the field, as the rest of a line is.
struct tally {
  long checked = 0;
  long wrong = 0;

  void check(const std::string& text, std::size_t len) {
    ++checked;
    const char* first = text.data();
    const char* last = text.data() + len;
    double a = 12345.0;
    double b = 12345.0;
    const auto r = number_reader{}(first, last, a);
    const auto ref = std::from_chars(first, last, b, std::chars_format::general);
    const bool same =
        r.ptr == ref.ptr && r.ec == ref.ec && (ref.ec != std::errc{} || bits(a) == bits(b));
    if (!same) {
      if (++wrong <= 10) {
        UNSCOPED_INFO("\"" << std::string_view(first, len) << "\": ours " << (r.ptr - first)
                           << " bytes, " << a << "; from_chars " << (ref.ptr - first) << " bytes, "
                           << b);
      }
    }
  }
  void check(const std::string& text) { check(text, text.size()); }
};

std::string e18(double v) {
  char buf[64];
  const int n = std::snprintf(buf, sizeof buf, "%.18e", v);
  return {buf, static_cast<std::size_t>(n)};
}

/// "%.18e" text with the given digits (19 of them, as text) and exponent.
std::string shape(bool negative, const std::string& digits, int exponent, char e = 'e') {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%s%c.%s%c%c%02d", negative ? "-" : "", digits[0],
                digits.substr(1).c_str(), e, exponent < 0 ? '-' : '+', std::abs(exponent));
  return buf;
}

/// A double with random digits and a random exponent of the form's range: [1, 10) x 10^k,
/// k in [-99, 99].
template <class Engine>
double random_in_range(Engine& g) {
  std::uniform_real_distribution<double> mant(1.0, 10.0);
  std::uniform_int_distribution<int> scale(-99, 99);
  return mant(g) * std::pow(10.0, scale(g));
}

#if defined(QUATREGION_CLI_FAST_FLOAT)
/// True if the fast path itself reads the text (it does not hand it to std::from_chars).
bool fast(const std::string& text) {
  double v = 0.0;
  return quatregion::cli::detail_number::read_e18(text.data(), text.data() + text.size(), v) !=
         nullptr;
}
#endif

}  // namespace

TEST_CASE("number_reader: random digits at every exponent, both signs and both e's",
          "[cli][fast_number]") {
  auto g = quatregion::test::make_engine(1);
  std::uniform_int_distribution<int> digit(0, 9);
  tally t;
  long fast_taken = 0;
  for (int exponent = -99; exponent <= 99; ++exponent) {
    for (int k = 0; k < 400; ++k) {
      std::string d(19, '0');
      for (char& c : d) {
        c = static_cast<char>('0' + digit(g));
      }
      const std::string s = shape((k & 1) != 0, d, exponent, (k & 2) != 0 ? 'E' : 'e');
      t.check(s);
#if defined(QUATREGION_CLI_FAST_FLOAT)
      fast_taken += fast(s) ? 1 : 0;
#else
      ++fast_taken;
#endif
    }
  }
  CHECK(t.wrong == 0);
  // The fast step gives up only within a tiny fraction of an ulp of a halfway point.
  CHECK(fast_taken >= t.checked - t.checked / 1000);
}

TEST_CASE("number_reader: numpy's text of random doubles at every scale", "[cli][fast_number]") {
  auto g = quatregion::test::make_engine(2);
  tally t;
  for (int k = 0; k < 200000; ++k) {
    const double v = (k & 1 ? -1.0 : 1.0) * random_in_range(g);
    const std::string s = e18(v);
    t.check(s);
    // numpy's 19 digits always read back as the double they were printed from.
    double back = 0.0;
    number_reader{}(s.data(), s.data() + s.size(), back);
    if (bits(back) != bits(v)) {
      ++t.wrong;
    }
  }
  // The unit quaternion components of bench/cli_pipeline.py's input (normal samples
  // normalised, as it makes them).
  std::normal_distribution<double> n01;
  for (int k = 0; k < 50000; ++k) {
    const double q[4] = {n01(g), n01(g), n01(g), n01(g)};
    const double norm = std::sqrt(q[0] * q[0] + q[1] * q[1] + q[2] * q[2] + q[3] * q[3]);
    for (const double c : q) {
      t.check(e18(c / norm));
    }
  }
  CHECK(t.wrong == 0);
}

TEST_CASE("number_reader: halfway points and their neighbours", "[cli][fast_number]") {
  auto g = quatregion::test::make_engine(3);
  tally t;
  for (int k = 0; k < 20000; ++k) {
    const double v = random_in_range(g);
    const double next = std::nextafter(v, 2.0 * v);
    // The midpoint's 19-digit text, and the texts one unit of the last digit either side.
    const long double mid = (static_cast<long double>(v) + static_cast<long double>(next)) / 2;
    char buf[64];
    std::snprintf(buf, sizeof buf, "%.18Le", mid);
    const std::string s = buf;
    t.check(s);
    std::string d = s.substr(0, 1) + s.substr(2, 18);
    const int exponent = std::stoi(s.substr(21));
    for (const int step : {-1, 1}) {
      std::string m = d;
      int i = 18;
      while (i >= 0) {  // add or subtract one unit in the last place
        int c = m[static_cast<std::size_t>(i)] - '0' + step;
        if (c >= 0 && c <= 9) {
          m[static_cast<std::size_t>(i)] = static_cast<char>('0' + c);
          break;
        }
        m[static_cast<std::size_t>(i)] = step > 0 ? '0' : '9';
        --i;
      }
      if (i >= 0) {
        t.check(shape(false, m, exponent));
      }
    }
  }
  // Exact halfway points between neighbouring doubles, ties to even: 2^53 + 1 and 2^54 + 2.
  t.check("9.007199254740993000e+15");
  t.check("1.801439850948198600e+16");
  t.check("-9.007199254740993000e+15");
  CHECK(t.wrong == 0);
}

#if defined(QUATREGION_CLI_FAST_FLOAT)
TEST_CASE("number_reader: the values the fast step cannot decide go to std::from_chars",
          "[cli][fast_number]") {
  // fast_float's 128-bit product gives up (power2 < 0) when its low word is all ones outside
  // the exponents where it is exact. For a 19-digit w of the form (w >= 2^63, so it is not
  // shifted) that is w * P = -1 mod 2^64 for the table's 64-bit P of 5^q: w = -P^-1 when P is
  // odd. Found from the library's own table, so the case follows its version.
  using powers = fast_float::powers;
  tally t;
  int undecided = 0;
  for (int q = -117; q <= 81; ++q) {
    const std::uint64_t p = powers::power_of_five_128[2 * (q - powers::smallest_power_of_five)];
    if ((p & 1) == 0) {
      continue;
    }
    std::uint64_t inv = p;  // Newton's iteration for the inverse modulo 2^64
    for (int i = 0; i < 6; ++i) {
      inv *= 2 - p * inv;
    }
    const std::uint64_t w = ~inv + 1;
    if ((w >> 63) == 0 || w > 9999999999999999999ULL) {
      continue;
    }
    const auto am = fast_float::compute_float<fast_float::binary_format<double>>(q, w);
    if (am.power2 >= 0) {
      continue;
    }
    ++undecided;
    const std::string s = shape((q & 1) != 0, std::to_string(w), q + 18);
    CHECK_FALSE(fast(s));  // handed on, not rounded from an invalid product
    t.check(s);
  }
  CHECK(undecided > 0);  // 4 with fast_float 3.9
  CHECK(t.wrong == 0);
}
#endif

TEST_CASE("number_reader: zeros and the ends of the form", "[cli][fast_number]") {
  tally t;
  for (const char* s :
       {"0.000000000000000000e+00", "-0.000000000000000000e+00", "0.000000000000000000e-99",
        "-0.000000000000000000e+99", "9.999999999999999999e+99", "-9.999999999999999999e+99",
        "1.000000000000000000e-99", "0.000000000000000001e-99", "0.123456789012345678e+05",
        "1.000000000000000000e+00", "5.000000000000000000e-01", "1.797693134862315708e+99",
        "9.999999999999999999E-99"}) {
    t.check(s);
#if defined(QUATREGION_CLI_FAST_FLOAT)
    CHECK(fast(s));
#endif
  }
  double z = 1.0;
  const std::string neg = "-0.000000000000000000e+00";
  number_reader{}(neg.data(), neg.data() + neg.size(), z);
  CHECK(std::signbit(z));
  CHECK(z == 0.0);
  CHECK(t.wrong == 0);
}

TEST_CASE("number_reader: every near-miss shape", "[cli][fast_number]") {
  const std::string base = "-5.351355752891954198e-01";
  tally t;
  // Each byte replaced by each of a set of bytes that a line may hold.
  const std::string subst = "0159.-+eEx ,\t\r";
  for (std::size_t i = 0; i < base.size(); ++i) {
    for (const char c : subst) {
      std::string s = base;
      s[i] = c;
      t.check(s);
    }
    // A byte dropped, and one inserted.
    std::string dropped = base;
    dropped.erase(i, 1);
    t.check(dropped);
    for (const char c : {'7', '.', 'e'}) {
      std::string ins = base;
      ins.insert(i, 1, c);
      t.check(ins);
    }
  }
  // What may follow the token, and the token cut short by the end of the field.
  for (const std::string tail : {"", ",", " ", "\t", "7", "0", ".5", "e1", "x"}) {
    t.check(base + tail);
    t.check("5.351355752891954198e-01" + tail);
  }
  for (std::size_t len = 0; len <= base.size(); ++len) {
    t.check(base + "9", len);  // the byte after the field's end is a digit, out of bounds
  }
  // One fraction digit more or less, three exponent digits, a '+' sign, no exponent sign.
  for (const char* s :
       {"5.35135575289195419e-01", "5.3513557528919541980e-01", "5.351355752891954198e-001",
        "5.351355752891954198e+100", "+5.351355752891954198e-01", "5.351355752891954198e01",
        "55.35135575289195419e-01", "--5.351355752891954198e-01", "-.5351355752891954198e-01",
        "5.351355752891954198e-0"}) {
    t.check(s);
#if defined(QUATREGION_CLI_FAST_FLOAT)
    CHECK_FALSE(fast(s));
#endif
  }
  CHECK(t.wrong == 0);
}

TEST_CASE("cli::parse_record gives the library tokenizer's records", "[cli][fast_number]") {
  auto g = quatregion::test::make_engine(4);
  std::normal_distribution<double> n01;
  std::uniform_int_distribution<int> pick(0, 7);
  const char* seps[] = {",", ", ", " ", "\t", " , ", ",,", "  ", ","};
  long wrong = 0;
  for (int k = 0; k < 50000; ++k) {
    std::string line;
    const int fields = 3 + pick(g) % 3;
    for (int f = 0; f < fields; ++f) {
      if (f > 0) {
        line += seps[pick(g)];
      }
      std::string num = e18(n01(g));
      if (pick(g) == 0) {  // now and then a damaged number
        num[static_cast<std::size_t>(pick(g)) * 3 % num.size()] = "x+.e9"[pick(g) % 5];
      }
      line += num;
    }
    double a[9] = {};
    double b[9] = {};
    const auto ra = quatregion::cli::parse_record(line, 4, a);
    const auto rb = quatregion::io::parse_record(line, 4, b);
    bool same = ra.status == rb.status && ra.field == rb.field && ra.found == rb.found &&
                ra.token == rb.token;
    for (int i = 0; same && ra.ok() && i < 4; ++i) {
      same = bits(a[i]) == bits(b[i]);
    }
    if (!same && ++wrong <= 10) {
      UNSCOPED_INFO("record \"" << line << "\"");
    }
  }
  CHECK(wrong == 0);
}
