// libFuzzer target: the CLI's record layer (line reader, the library's one tokenizer of
// io/tokenizer.hpp that records and maneuver files share, number formatting) and the
// conversions behind each core command (src/cli/kernels.hpp).
//
// Input: byte 0 picks the command and its flags, byte 1 the Euler convention(s), the rest is
// the text stream. It is read through line_reader with tiny blocks (so records straddle block
// edges) and each record is parsed and converted. Any violated invariant traps:
//  - a parsed record holds only finite numbers, and its fields print and read back exactly;
//  - a converted row that is not an error has finite values in the documented ranges:
//    angles (-180, 180] x [-90, 90] or [0, 180] x (-180, 180] (or radians), quaternions of
//    unit norm with w >= 0, rotation matrices with entries in [-1, 1];
//  - the tokenizer agrees with itself: a record's fields split by io::split_fields read one by
//    one with io::parse_number give the same numbers as io::parse_record, and the CLI's
//    parse_record (its faster number reader) gives the same record, bit for bit; escaped text is
//    printable ASCII only; the same line as a maneuver file parses without crashing;
//  - error messages are built without touching memory out of bounds (ASan).
#include <array>
#include <charconv>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstring>
#include <quatregion/euler_sequence.hpp>
#include <quatregion/io/maneuver_text.hpp>
#include <quatregion/io/tokenizer.hpp>
#include <string>
#include <string_view>

#include "kernels.hpp"
#include "record_io.hpp"

namespace {

using namespace quatregion;
using namespace quatregion::cli;

void check(bool ok) {
  if (!ok) {
    __builtin_trap();
  }
}

struct memory_source {
  const char* p;
  std::size_t left;
  std::size_t chunk;
  std::ptrdiff_t operator()(char* buf, std::size_t n) noexcept {
    const std::size_t k = std::min({n, left, chunk});
    std::memcpy(buf, p, k);
    p += k;
    left -= k;
    return static_cast<std::ptrdiff_t>(k);
  }
};

void check_roundtrip(double v) {
  char buf[48];
  char* end = write_shortest(buf, v);
  double back = 0;
  check(parse_number(std::string_view(buf, static_cast<std::size_t>(end - buf)), back) ==
        parse_status::ok);
  check(back == v);
  // The bytes of std::to_chars (shortest.hpp lays Dragonbox's digits out as it does).
  char ref[48];
  char* ref_end = std::to_chars(ref, ref + sizeof ref, v == 0.0 ? 0.0 : v).ptr;
  check(std::string_view(buf, static_cast<std::size_t>(end - buf)) ==
        std::string_view(ref, static_cast<std::size_t>(ref_end - ref)));
  char buf2[32];
  check(write_rounded(buf2, v) > buf2);
}

void check_angles(const row& r, euler_convention c, bool degrees) {
  const double half = degrees ? 180.0 : 3.141592653589793;
  check(r.v[0] > -half && r.v[0] <= half);
  check(r.v[2] > -half && r.v[2] <= half);
  if (c.tait_bryan()) {
    check(r.v[1] >= -half / 2 && r.v[1] <= half / 2);
  } else {
    check(r.v[1] >= 0 && r.v[1] <= half);
  }
  check(r.distance >= 0 && r.distance <= 1.5707963267948968);
  if (r.status == euler_status::singular) {
    check(r.v[2] == 0.0);
  }
}

void check_quaternion(const row& r, bool scalar_last) {
  const double w = scalar_last ? r.v[3] : r.v[0];
  check(w >= 0);
  const double n2 = r.v[0] * r.v[0] + r.v[1] * r.v[1] + r.v[2] * r.v[2] + r.v[3] * r.v[3];
  check(std::fabs(n2 - 1.0) < 1e-9);
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size < 2) {
    return 0;
  }
  const unsigned cmd = data[0] % 5U;
  const bool degrees = (data[0] & 0x08U) == 0;
  const bool scalar_last = (data[0] & 0x10U) != 0;
  const bool normalize = (data[0] & 0x20U) != 0;
  const euler_convention conv_a = all_conventions[data[1] % 24U];
  const euler_convention conv_b = all_conventions[(data[1] / 24U) % 24U];
  const std::size_t chunk = 1U + (data[0] >> 6U) * 5U;  // 1, 6, 11 or 16 bytes per read
  static constexpr std::array<std::size_t, 5> fields = {4, 3, 3, 4, 9};
  const std::size_t nf = fields[cmd];

  line_reader<memory_source> reader(
      memory_source{reinterpret_cast<const char*>(data + 2), size - 2, chunk}, 16, 256);
  std::string_view line;
  while (true) {
    const auto st = reader.next(line);
    if (st == line_reader<memory_source>::status::eof ||
        st == line_reader<memory_source>::status::read_error) {
      break;
    }
    if (st == line_reader<memory_source>::status::too_long) {
      continue;  // one bad record: the reader skips to the next newline
    }
    check(line.size() <= 256);
    for (const char c : io::escape(line, line.size())) {
      check(c >= 0x20 && c < 0x7f);
    }
    std::array<double, max_fields> a{};
    const io::record_result whole = io::parse_record(line, nf, a.data());
    {
      std::array<std::string_view, max_fields> tok{};
      std::array<double, max_fields> b{};
      const io::record_result split = io::split_fields(line, tok.data(), nf);
      if (whole.ok()) {
        check(split.ok() && split.found == nf);
        for (std::size_t i = 0; i < nf; ++i) {
          check(io::parse_number(tok[i], b[i]) == io::token_status::ok);
          check(b[i] == a[i] || (b[i] == 0.0 && a[i] == 0.0));
        }
      }
      const auto man = parse_maneuvers<double>(line);
      if (man) {
        check(command_schedule<double>::valid(man.commands));
      }
    }
    if (is_skippable(line)) {
      continue;
    }
    std::array<double, max_fields> in{};
    const parse_result pr = parse_record(line, nf, in.data());
    // The CLI's number reader (fast_number.hpp) changes nothing the library's tokenizer gives.
    check(pr.status == whole.status && pr.field == whole.field && pr.found == whole.found &&
          pr.token == whole.token);
    for (std::size_t i = 0; pr.ok() && i < nf; ++i) {
      check(std::memcmp(&in[i], &a[i], sizeof(double)) == 0);
    }
    if (!pr.ok()) {
      const std::string msg = describe(pr, nf, "fields");
      check(!msg.empty());
      check(pr.status == parse_status::binary || pr.status == parse_status::too_few ||
            (pr.field >= 1 && pr.field <= nf + 1));
      (void)printable(line);
      continue;
    }
    check(pr.found == nf);
    for (std::size_t i = 0; i < nf; ++i) {
      check(std::isfinite(in[i]));
      check_roundtrip(in[i]);
    }
    row r;
    switch (cmd) {
      case 0:
        quat2euler_block(in.data(), 1, &r, {conv_a, degrees, scalar_last});
        break;
      case 1:
        euler2quat_block(in.data(), 1, &r, {conv_a, degrees, scalar_last});
        break;
      case 2:
        euler2euler_block(in.data(), 1, &r, {conv_a, conv_b, degrees});
        break;
      case 3:
        quat2matrix_block(in.data(), 1, &r, {scalar_last});
        break;
      default:
        matrix2quat_block(in.data(), 1, &r, {scalar_last, normalize, 1e-9});
        break;
    }
    if (!r.ok()) {
      continue;
    }
    for (const double v : r.v) {
      check(std::isfinite(v));
    }
    switch (cmd) {
      case 0:
        check_angles(r, conv_a, degrees);
        break;
      case 2:
        // Angles so large that their sines lose all precision still give a valid rotation.
        check_angles(r, conv_b, degrees);
        break;
      case 1:
      case 4:
        check_quaternion(r, scalar_last);
        break;
      default:
        for (std::size_t i = 0; i < 9; ++i) {
          check(std::fabs(r.v[i]) <= 1.0 + 1e-12);
        }
        break;
    }
    for (const double v : r.v) {
      check_roundtrip(v);
    }
  }
  return 0;
}
