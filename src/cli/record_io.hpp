/// @file record_io.hpp
/// The CLI's record layer, free of CLI11 so the fuzzer (fuzz/record_fuzzer.cpp) can include
/// it: splitting a line into numbers, incremental line reading from any byte source, shortest
/// round-trip number formatting and a buffered, error-checked writer.
///
/// Input grammar of one record (one line): the library's tokenizer (io/tokenizer.hpp, rules
/// there and in docs/cli.md): numbers separated by commas and/or blanks (space, tab); "1,2,3",
/// "1 2 3" and "1, 2 ,3" are the same record; two commas in a row leave an empty field, which
/// is an error. Numbers are what std::from_chars reads (decimal or scientific) with an optional
/// leading '+'; NaN, infinities and values above the doubles are rejected, values below the
/// subnormals read as 0.
#pragma once

#include <algorithm>
#include <cerrno>
#include <charconv>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstring>
#include <quatregion/io/tokenizer.hpp>
#include <string>
#include <string_view>
#include <system_error>
#include <vector>

#include "fast_number.hpp"
#include "shortest.hpp"

namespace quatregion::cli {

/// The most numbers in one record (a 3x3 matrix).
inline constexpr std::size_t max_fields = 9;

/// The longest accepted line (bytes, without the newline).
inline constexpr std::size_t max_line_length = std::size_t{1} << 20;

// --- one record ----------------------------------------------------------------------------
// The tokenizer is the library's (io/tokenizer.hpp), shared with the maneuver parser; these
// names keep the CLI's vocabulary.

/// Why a record was rejected.
using parse_status = io::token_status;
/// The outcome of parse_record: `field` is 1-based (0 when the whole line is at fault).
using parse_result = io::record_result;
using io::has_control_byte;
using io::is_blank;
using io::parse_number;

/// io::parse_record with the CLI's number reader (fast_number.hpp): the same results, faster
/// on numpy's "%.18e" numbers.
[[nodiscard]] inline parse_result parse_record(std::string_view line, std::size_t expected,
                                               double* out) noexcept {
  return io::parse_record(line, expected, out, number_reader{});
}

/// A token as it may be shown in a message: io::escape (at most 40 bytes; printable ASCII as
/// is, every other byte as \xNN), so garbage input cannot garble the terminal.
[[nodiscard]] inline std::string printable(std::string_view s) {
  return io::escape(s);
}

/// The message for a rejected record (without the "line N" prefix): e.g.
/// `field 3: "1.2.3" is not a number`. `names` lists the fields ("w x y z").
[[nodiscard]] inline std::string describe(const parse_result& r, std::size_t expected,
                                          std::string_view names) {
  const std::string f = "field " + std::to_string(r.field) + ": ";
  const std::string tok = "\"" + printable(r.token) + "\" ";
  const std::string want =
      "expected " + std::to_string(expected) + " numbers (" + std::string(names) + ")";
  switch (r.status) {
    case parse_status::ok:
      return "ok";
    case parse_status::empty_field:
      return f + "empty field (two separators in a row)";
    case parse_status::not_a_number:
    case parse_status::not_finite:
    case parse_status::out_of_range:
      return f + tok + std::string(io::reason(r.status));
    case parse_status::too_few:
      return want + ", found " + std::to_string(r.found);
    case parse_status::too_many:
      return want + ", found " + std::to_string(r.found);
    case parse_status::binary:
      return std::string(io::reason(r.status));
  }
  return "unknown error";
}

// --- incremental line reading ----------------------------------------------------------------

/// Reads lines from a byte source in large blocks, in constant memory. The source is any
/// callable `std::ptrdiff_t(char* buf, std::size_t n)` returning the bytes read, 0 at end of
/// input, or -1 on error (errno set). Lines end in '\n'; a trailing '\r' is removed, a UTF-8
/// byte order mark at the start of the input is skipped, and a last line without '\n' counts.
/// A line longer than `max_line` is reported once as too_long (its number is line_number());
/// the next call goes on after its newline, having skipped the rest in constant memory.
template <class Source>
class line_reader {
 public:
  enum class status : std::uint8_t { line, eof, too_long, read_error };

  explicit line_reader(Source src, std::size_t block = std::size_t{1} << 20,
                       std::size_t max_line = max_line_length)
      : src_(std::move(src)), block_(block), max_line_(max_line), buf_(block + max_line + 1) {}

  /// The next line in `line` (valid until the next call). On too_long the line is
  /// `line_number()`; on read_error `error_number()` holds errno.
  status next(std::string_view& line) {
    while (true) {
      const char* nl = static_cast<const char*>(std::memchr(buf_.data() + pos_, '\n', end_ - pos_));
      if (skipping_) {  // the rest of an over-long line
        if (nl != nullptr) {
          pos_ = static_cast<std::size_t>(nl - buf_.data()) + 1;
          skipping_ = false;
          continue;
        }
        pos_ = end_ = 0;
        if (eof_) {
          skipping_ = false;
          return status::eof;
        }
        if (!fill()) {
          return status::read_error;
        }
        continue;
      }
      if (nl != nullptr) {
        const std::size_t len = static_cast<std::size_t>(nl - (buf_.data() + pos_));
        if (len > max_line_) {
          ++line_no_;
          pos_ += len + 1;
          return status::too_long;
        }
        line = finish(std::string_view(buf_.data() + pos_, len));
        pos_ += len + 1;
        return status::line;
      }
      if (end_ - pos_ > max_line_) {
        ++line_no_;
        skipping_ = true;
        pos_ = end_ = 0;
        return status::too_long;
      }
      if (eof_) {
        if (pos_ == end_) {
          return status::eof;
        }
        line = finish(std::string_view(buf_.data() + pos_, end_ - pos_));
        pos_ = end_;
        return status::line;
      }
      if (!fill()) {
        return status::read_error;
      }
    }
  }

  /// True if the next call returns without reading from the source (a whole line, or the end
  /// of input, is buffered): the caller may hand over its partial work before a blocking read.
  [[nodiscard]] bool has_buffered_line() const noexcept {
    return !skipping_ && (eof_ || std::memchr(buf_.data() + pos_, '\n', end_ - pos_) != nullptr);
  }

  /// 1-based number of the line last returned.
  [[nodiscard]] std::uint64_t line_number() const noexcept { return line_no_; }
  [[nodiscard]] int error_number() const noexcept { return errno_; }

 private:
  /// Moves the partial line to the front and reads another block after it.
  bool fill() {
    if (pos_ > 0) {
      std::memmove(buf_.data(), buf_.data() + pos_, end_ - pos_);
      end_ -= pos_;
      pos_ = 0;
    }
    const std::size_t room = std::min(block_, buf_.size() - end_);
    std::ptrdiff_t got = -1;
    do {
      got = src_(buf_.data() + end_, room);
    } while (got < 0 && errno == EINTR);
    if (got < 0) {
      errno_ = errno;
      return false;
    }
    if (got == 0) {
      eof_ = true;
    }
    end_ += static_cast<std::size_t>(got);
    return true;
  }

  std::string_view finish(std::string_view l) noexcept {
    ++line_no_;
    if (line_no_ == 1) {
      l = io::strip_bom(l);
    }
    return io::strip_cr(l);
  }

  Source src_;
  std::size_t block_;
  std::size_t max_line_;
  std::vector<char> buf_;
  std::size_t pos_{0};
  std::size_t end_{0};
  bool eof_{false};
  bool skipping_{false};
  std::uint64_t line_no_{0};
  int errno_{0};
};

/// True for a line that carries no record: empty, blanks only, or a '#' comment.
[[nodiscard]] inline bool is_skippable(std::string_view line) noexcept {
  std::size_t i = 0;
  while (i < line.size() && is_blank(line[i])) {
    ++i;
  }
  return i == line.size() || line[i] == '#';
}

// --- output ----------------------------------------------------------------------------------

/// The guard that keeps NaN and infinity out of every output: write_shortest and
/// write_rounded count each non-finite number they format (the driver checks the count after
/// each row and turns a row that printed one into a bad record), except while `nan_text` is
/// set: then they print that text instead ("nan", or "null" in JSON) for the NaN rows that
/// --on-error nan asks for. Per thread: formatting runs on one thread.
struct number_guard_state {
  std::uint64_t nonfinite{0};
  const char* nan_text{nullptr};
};
inline thread_local number_guard_state number_guard{};

namespace detail {
/// Handles a non-finite v (see number_guard); returns the end pointer, or nullptr if v is finite.
inline char* guard_number(char* buf, double v) noexcept {
  if (std::isfinite(v)) {
    return nullptr;
  }
  if (number_guard.nan_text != nullptr) {
    const std::size_t n = std::strlen(number_guard.nan_text);
    std::memcpy(buf, number_guard.nan_text, n < 31 ? n : 31);
    return buf + (n < 31 ? n : 31);
  }
  ++number_guard.nonfinite;
  return nullptr;
}
}  // namespace detail

/// Writes the shortest decimal form that reads back to the same double (the bytes of
/// std::to_chars without precision, shortest.hpp); -0 prints as 0. Returns the end pointer.
/// `buf` needs 48 bytes (all of which may be written; the text is at most 24).
inline char* write_shortest(char* buf, double v) noexcept {
  if (char* p = detail::guard_number(buf, v)) {
    return p;
  }
  if (v == 0.0) {
    v = 0.0;  // drop the sign of -0
  }
  return shortest_chars(buf, v);
}

/// Writes v with 12 significant digits (for people; csv and json are exact).
inline char* write_rounded(char* buf, double v) noexcept {
  if (char* p = detail::guard_number(buf, v)) {
    return p;
  }
  char* p = std::to_chars(buf, buf + 32, v, std::chars_format::general, 12).ptr;
  if (p - buf == 2 && buf[0] == '-' && buf[1] == '0') {  // -0 after rounding
    buf[0] = '0';
    p = buf + 1;
  }
  return p;
}

/// A buffered writer to a byte sink `std::ptrdiff_t(const char*, std::size_t)` (bytes
/// written or -1 with errno). After the first failed write it drops all output and `failed()`
/// is true, so the caller can stop and report `error_number()`.
template <class Sink>
class buffered_writer {
 public:
  explicit buffered_writer(Sink sink, std::size_t capacity = std::size_t{1} << 20)
      : sink_(std::move(sink)), buf_(capacity) {}

  void put(std::string_view s) {
    if (s.size() > buf_.size() - len_) {
      flush();
      if (s.size() > buf_.size()) {
        write_all(s.data(), s.size());
        return;
      }
    }
    std::memcpy(buf_.data() + len_, s.data(), s.size());
    len_ += s.size();
  }
  void put(char c) {
    if (len_ == buf_.size()) {
      flush();
    }
    buf_[len_++] = c;
  }
  /// Shortest round-trip form.
  void number(double v) {
    reserve(48);
    len_ = static_cast<std::size_t>(write_shortest(buf_.data() + len_, v) - buf_.data());
  }
  /// Rounded form for text output.
  void rounded(double v) {
    reserve(32);
    len_ = static_cast<std::size_t>(write_rounded(buf_.data() + len_, v) - buf_.data());
  }
  /// Writes out the buffer; false once any write has failed.
  bool flush() {
    if (len_ > 0) {
      write_all(buf_.data(), len_);
      flushed_ += len_;
      len_ = 0;
    }
    return !failed_;
  }
  /// Starts a row that may be taken back: makes room for `room` bytes (a row that stays
  /// within them is never partly written out) and returns its position.
  std::uint64_t begin_row(std::size_t room) {
    if (buf_.size() - len_ < room) {
      flush();
    }
    return flushed_ + len_;
  }
  /// Takes back everything put since begin_row returned `mark`; false if part of it has
  /// already been written out.
  bool rollback(std::uint64_t mark) noexcept {
    if (mark < flushed_) {
      return false;
    }
    len_ = static_cast<std::size_t>(mark - flushed_);
    return true;
  }
  [[nodiscard]] bool failed() const noexcept { return failed_; }
  [[nodiscard]] int error_number() const noexcept { return errno_; }
  /// The sink (e.g. to point it at an output opened after the first row was formatted).
  [[nodiscard]] Sink& sink() noexcept { return sink_; }

 private:
  void reserve(std::size_t n) {
    if (buf_.size() - len_ < n) {
      flush();
    }
  }
  void write_all(const char* p, std::size_t n) {
    while (n > 0 && !failed_) {
      const std::ptrdiff_t w = sink_(p, n);
      if (w < 0) {
        if (errno == EINTR) {
          continue;
        }
        failed_ = true;
        errno_ = errno;
        return;
      }
      if (w == 0) {
        failed_ = true;
        errno_ = EIO;
        return;
      }
      p += w;
      n -= static_cast<std::size_t>(w);
    }
  }

  Sink sink_;
  std::vector<char> buf_;
  std::size_t len_{0};
  std::uint64_t flushed_{0};
  bool failed_{false};
  int errno_{0};
};

}  // namespace quatregion::cli
