// Tests for src/cli/shortest.hpp: the CLI's shortest printing gives the bytes of
// std::to_chars(first, last, v) for every kind of double (the reference is the toolchain's own
// to_chars, an independent implementation: Ryu in libstdc++). Random bit patterns cover every
// exponent; random values at every decimal scale cover the fixed/scientific choice near its
// boundaries; the lists below cover the edges (subnormals, the largest and smallest doubles,
// powers of ten, integers where the fixed form needs padding, halves and the 15-17 digit
// values of everyday angles), and each value's neighbours one ulp away.
#include "shortest.hpp"

#include <cfloat>
#include <charconv>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <limits>
#include <random>
#include <string>
#include <string_view>

#include "record_io.hpp"
#include "support/catch.hpp"
#include "support/random.hpp"

using quatregion::cli::shortest_chars;

namespace {

std::string reference(double v) {
  char buf[64];
  return {buf, std::to_chars(buf, buf + sizeof buf, v).ptr};
}

std::string ours(double v) {
  char buf[48];
  return {buf, shortest_chars(buf, v)};
}

/// Counts the values whose text differs (reported, the first few, with their bits).
struct tally {
  long checked = 0;
  long differ = 0;
  void check(double v) {
    if (!std::isfinite(v)) {
      return;
    }
    ++checked;
    const std::string want = reference(v);
    const std::string got = ours(v);
    if (want != got) {
      ++differ;
      if (differ <= 8) {
        std::uint64_t bits = 0;
        std::memcpy(&bits, &v, sizeof bits);
        UNSCOPED_INFO("bits 0x" << std::hex << bits << std::dec << ": std::to_chars '" << want
                                << "', shortest_chars '" << got << "'");
      }
    }
  }
  void check_around(double v) {
    check(v);
    check(std::nextafter(v, std::numeric_limits<double>::infinity()));
    check(std::nextafter(v, -std::numeric_limits<double>::infinity()));
    check(-v);
  }
};

}  // namespace

TEST_CASE("shortest_chars: the bytes of std::to_chars on random bit patterns", "[cli][shortest]") {
  auto g = quatregion::test::make_engine(91);
  std::uniform_int_distribution<std::uint64_t> bits;
  tally t;
  for (int i = 0; i < 2000000; ++i) {
    const std::uint64_t b = bits(g);
    double v = 0;
    std::memcpy(&v, &b, sizeof v);
    t.check(v);
  }
  CHECK(t.checked > 1990000);
  CHECK(t.differ == 0);
}

TEST_CASE("shortest_chars: the bytes of std::to_chars at every decimal scale", "[cli][shortest]") {
  auto g = quatregion::test::make_engine(92);
  std::uniform_real_distribution<double> unit(1.0, 10.0);
  std::uniform_int_distribution<int> digits(1, 17);
  tally t;
  // Around every power of ten from the subnormals to the largest doubles: values of full
  // precision, and values of few digits (d.ddd with 1-17 digits), where the fixed and
  // scientific forms trade places.
  for (int e = -324; e <= 308; ++e) {
    const double scale = std::pow(10.0, e);
    for (int i = 0; i < 400; ++i) {
      t.check(unit(g) * scale);
      const int n = digits(g);
      const double m = std::round(unit(g) * std::pow(10.0, n - 1)) / std::pow(10.0, n - 1);
      t.check_around(m * scale);
    }
    t.check_around(scale);
  }
  // Angles in degrees and radians, as the conversions print them.
  std::uniform_real_distribution<double> angle(-180.0, 180.0);
  for (int i = 0; i < 300000; ++i) {
    const double a = angle(g);
    t.check(a);
    t.check(a * 0.017453292519943295);
  }
  CHECK(t.differ == 0);
}

TEST_CASE("shortest_chars: the bytes of std::to_chars on the edge values", "[cli][shortest]") {
  tally t;
  const double edges[] = {DBL_MIN,
                          DBL_MAX,
                          DBL_EPSILON,
                          std::numeric_limits<double>::denorm_min(),
                          2 * std::numeric_limits<double>::denorm_min(),
                          DBL_MIN - std::numeric_limits<double>::denorm_min(),
                          0.1,
                          0.2,
                          0.3,
                          1.0 / 3.0,
                          2.0 / 3.0,
                          0.5,
                          1.5,
                          2.5,
                          0.001,
                          0.0001,
                          0.00001,
                          0.000123,
                          0.0000123,
                          1e-5,
                          1.2e-5,
                          123456789012.0,
                          1e15,
                          1e16,
                          1e17,
                          1e21,
                          1e22,
                          1e23,
                          9007199254740992.0,
                          9007199254740994.0,
                          18446744073709551616.0,
                          1.7976931348623157e308,
                          2.2250738585072014e-308,
                          5e-324,
                          4.9406564584124654e-324,
                          179.99999999999997,
                          180.0,
                          90.0,
                          45.00000000000001,
                          3.141592653589793,
                          1.5707963267948966,
                          6.283185307179586,
                          57.29577951308232};
  for (double v : edges) {
    t.check_around(v);
  }
  // Integers (the fixed form with padding zeros: std::to_chars prints the exact value) and
  // halves, every power of two.
  for (int k = -1074; k <= 1023; ++k) {
    t.check_around(std::ldexp(1.0, k));
  }
  for (std::uint64_t n = 1; n < 100000; n = n * 3 + 1) {
    t.check_around(static_cast<double>(n));
    t.check_around(static_cast<double>(n) + 0.5);
  }
  CHECK(t.checked > 8000);
  CHECK(t.differ == 0);
}

TEST_CASE("write_shortest: -0 prints as 0 and every value reads back", "[cli][shortest]") {
  char buf[48];
  CHECK(std::string_view(buf, quatregion::cli::write_shortest(buf, -0.0)) == "0");
  CHECK(std::string_view(buf, quatregion::cli::write_shortest(buf, 0.0)) == "0");
  auto g = quatregion::test::make_engine(93);
  std::uniform_int_distribution<std::uint64_t> bits;
  int bad = 0;
  for (int i = 0; i < 200000; ++i) {
    const std::uint64_t b = bits(g);
    double v = 0;
    std::memcpy(&v, &b, sizeof v);
    if (!std::isfinite(v)) {
      continue;
    }
    char* end = quatregion::cli::write_shortest(buf, v);
    double back = 0;
    const auto r = std::from_chars(buf, end, back);
    bad += (r.ec != std::errc{} || r.ptr != end || back != v) ? 1 : 0;
  }
  CHECK(bad == 0);
}
