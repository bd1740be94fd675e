// The record pipeline of the quatregion record commands (stream.hpp): command-line values,
// and the threaded stream (read -> parse -> convert on one thread, format -> write on the other).
#include "stream.hpp"

#include <poll.h>
#include <unistd.h>

#include <algorithm>
#include <array>
#include <atomic>
#include <chrono>
#include <cmath>
#include <condition_variable>
#include <cstdlib>
#include <deque>
#include <exception>
#include <iostream>
#include <mutex>
#include <string>
#include <thread>
#include <vector>

#include "files.hpp"

namespace quatregion::cli {

namespace {

constexpr std::size_t block_records = 4096;
/// Room kept free in the output buffer before each row, so a row that printed a non-finite
/// number can be taken back whole (the longest row, paper's text report, is a few KiB).
constexpr std::size_t row_room = 64 * 1024;
/// A partial block is handed over after this long, even while records keep arriving.
constexpr auto max_hold = std::chrono::milliseconds(100);

constexpr std::string_view nonfinite_message =
    "the result is not finite (an intermediate value overflowed): no row is written";

std::string row_error_text(const row& r) {
  std::string s(r.error);
  if (!std::isnan(r.error_value)) {
    char buf[32];
    s.append(buf, write_rounded(buf, r.error_value));
  }
  s += r.hint;
  return s;
}

/// Applies command_io::degree_fields to a parsed record (the rare huge angles only).
void reduce_degree_fields(std::string_view line, double* v, const command_io& io) {
  if (io.degree_fields == 0) {
    return;
  }
  bool huge = false;
  for (std::size_t k = 0; k < io.in_fields; ++k) {
    huge = huge || (((io.degree_fields >> k) & 1U) != 0 && std::fabs(v[k]) >= 9007199254740992.0);
  }
  if (!huge) {
    return;
  }
  std::array<std::string_view, max_fields> tok{};
  if (!io::split_fields(line, tok.data(), max_fields).ok()) {
    return;
  }
  for (std::size_t k = 0; k < io.in_fields; ++k) {
    if (((io.degree_fields >> k) & 1U) != 0) {
      v[k] = io::reduced_degrees(tok[k], v[k]);
    }
  }
}

/// Formats one good row into w; false (and nothing written) if it would print NaN or inf.
bool put_row(const row& r, const command_io& io, format f, bool single, bool status,
             output_writer& w) {
  const std::uint64_t mark = w.begin_row(row_room);
  const std::uint64_t before = number_guard.nonfinite;
  format_row(r, io, f, single, status, w);
  if (number_guard.nonfinite != before) {
    number_guard.nonfinite = before;
    // The row fits in row_room, so it is still in the buffer.
    static_cast<void>(w.rollback(mark));
    return false;
  }
  return true;
}

void check_write(const output_writer& w, const output_file& out) {
  if (w.failed()) {
    throw cli_error{exit_io,
                    "write error on " + out.display() + ": " + errno_text(w.error_number())};
  }
}

/// Flushes, closes and renames the output into place; throws cli_error{1} on a write error.
void finish(output_writer& w, output_file& out) {
  if (!w.flush()) {
    check_write(w, out);
  }
  out.commit();
}

/// Single record from the command line: computed and formatted before the output is opened.
int run_values(const io_options& o, const command_io& io) {
  if (!o.input.empty()) {
    throw cli_error{exit_usage, "give the values on the command line or --input, not both"};
  }
  const format f = record_format(o.format_name, true);
  std::string joined;
  for (const std::string& v : o.values) {
    if (!joined.empty()) {
      joined += ' ';
    }
    joined += v;
  }
  std::array<double, max_fields> in{};
  if (io.in_fields > max_fields) {
    throw cli_error{exit_io, "internal error: too many fields"};
  }
  const parse_result pr = parse_record(joined, io.in_fields, in.data());
  if (!pr.ok()) {
    throw cli_error{exit_usage, "command line, " + describe(pr, io.in_fields, io.in_names)};
  }
  reduce_degree_fields(joined, in.data(), io);
  row r;
  io.convert(in.data(), 1, &r);
  if (!r.ok()) {
    throw cli_error{exit_usage, "command line: " + row_error_text(r)};
  }
  output_writer w(fd_sink{-1}, 256 * 1024);
  if (!put_row(r, io, f, true, o.status, w)) {
    throw cli_error{exit_usage, "command line: " + std::string(nonfinite_message)};
  }
  w.put('\n');
  output_file out;
  const input_file stdin_file{0, {}};
  out.open("--output", o.output, {&stdin_file});
  w.sink().fd = out.fd();
  finish(w, out);
  return exit_ok;
}

/// A block of parsed records, passed from the reading thread to the formatting one.
struct parsed_block {
  enum class mark : std::uint8_t { ok, nan_row, skipped, stop };
  std::vector<double> in;
  std::vector<std::uint64_t> lines;
  std::vector<mark> marks;
  std::vector<std::string> messages;  ///< for marks other than ok
  std::vector<row> rows;              ///< the conversion's rows, once `converted`
  std::size_t n{0};
  bool converted{false};
  bool last{false};   ///< no block follows
  int fatal_code{0};  ///< non-zero: after this block, fail with fatal_message
  std::string fatal_message;
};

/// A bounded hand-over of blocks between the two threads (three blocks in flight).
class block_queue {
 public:
  void push(parsed_block* b) {
    {
      const std::lock_guard<std::mutex> lock(m_);
      q_.push_back(b);
    }
    cv_.notify_one();
  }
  /// nullptr once cancelled.
  parsed_block* pop() {
    std::unique_lock<std::mutex> lock(m_);
    cv_.wait(lock, [this] { return !q_.empty() || cancelled_; });
    if (cancelled_) {
      return nullptr;
    }
    parsed_block* b = q_.front();
    q_.pop_front();
    return b;
  }
  /// True if no block waits in the queue now.
  bool empty() {
    const std::lock_guard<std::mutex> lock(m_);
    return q_.empty();
  }
  void cancel() {
    {
      const std::lock_guard<std::mutex> lock(m_);
      cancelled_ = true;
    }
    cv_.notify_all();
  }

 private:
  std::mutex m_;
  std::condition_variable cv_;
  std::deque<parsed_block*> q_;
  bool cancelled_{false};
};

struct fd_source {
  int fd{0};
  std::ptrdiff_t operator()(char* p, std::size_t n) const noexcept { return ::read(fd, p, n); }
};

/// True if a read of fd would block now (a live feed that has paused).
bool would_block(int fd) noexcept {
  pollfd p{fd, POLLIN, 0};
  return ::poll(&p, 1, 0) == 0;
}

/// Streams records through the conversion in blocks: a reading thread splits and parses
/// (read -> parse), the calling thread formats and writes each block in input order
/// (format -> write), so the two halves overlap. Each block's conversion runs on whichever
/// of the two has time for it: the reading thread converts a block when parsed blocks are
/// already waiting for the other thread, and leaves it to the other thread when that one is
/// waiting, so the two carry about the same work whether parsing or printing costs more.
/// A command whose rows do not hold all its results (command_io::rows_hold_results) is
/// always converted on the calling thread. Memory is constant: three blocks of 4096
/// records and their rows, plus the 2 MiB line buffer and the 1 MiB output buffer.
class stream_runner {
 public:
  stream_runner(const io_options& o, const command_io& io)
      : o_(o), io_(io), f_(record_format(o.format_name, false)), policy_(parse_policy(o.on_error)) {
    if (io.in_fields > max_fields || io.in_fields == 0) {
      throw cli_error{exit_io, "internal error: bad field count"};
    }
    for (parsed_block& b : blocks_) {
      b.in.resize(block_records * io.in_fields);
      b.lines.resize(block_records);
      b.marks.resize(block_records);
      b.messages.resize(block_records);
      b.rows.resize(block_records);
    }
  }

  int run() {
    in_ = open_input_file(o_.input, "input file");
    out_.open("--output", o_.output, {&in_});
    if (in_.fd == 0 && ::isatty(0) == 1) {
      std::cerr << "quatregion: reading records from the terminal (end with Ctrl-D; "
                   "--help for usage)\n";
    }
    for (parsed_block& b : blocks_) {
      free_.push(&b);
    }
    std::thread reader([this] { produce(); });
    reader_ = &reader;
    try {
      return consume_all();
    } catch (const cli_error& e) {
      // The reader may be blocked in read() on a slow stdin, and it uses this object and the
      // caller's options: unwinding past them while it runs would be a use after free. So the
      // process ends here, with the message main would print (all output is flushed or failed).
      free_.cancel();
      full_.cancel();
      discard_pending_output();
      std::cerr << "quatregion: " << e.message << std::endl;
      std::_Exit(e.code);
    } catch (...) {
      free_.cancel();
      full_.cancel();
      discard_pending_output();
      std::cerr << "quatregion: out of memory" << std::endl;
      std::_Exit(exit_io);
    }
  }

 private:
  /// The converting side of run(): returns normally only after the reader has finished.
  int consume_all() {
    struct joiner {
      std::thread& t;
      block_queue& a;
      block_queue& b;
      ~joiner() {
        if (std::uncaught_exceptions() == 0) {
          a.cancel();
          b.cancel();
          t.join();
        }
      }
    } join_on_exit{*reader_, free_, full_};

    output_writer w(fd_sink{out_.fd()});
    while (true) {
      parsed_block* b = full_.pop();
      if (b == nullptr) {
        break;
      }
      consume(*b, w);
      // Every block goes out at once: a live feed shows its rows as they come.
      static_cast<void>(w.flush());
      check_write(w, out_);
      if (b->fatal_code != 0) {
        throw cli_error{b->fatal_code, b->fatal_message};
      }
      const bool last = b->last;
      free_.push(b);
      if (last) {
        break;
      }
    }
    if (producer_failed_.load()) {
      throw cli_error{exit_io, "out of memory while reading the input"};
    }
    finish(w, out_);
    if (errors_ > 0) {
      std::cerr << "quatregion: " << errors_ << (errors_ == 1 ? " bad record " : " bad records ")
                << (policy_ == error_policy::skip ? "skipped" : "written as NaN rows") << '\n';
    }
    return exit_ok;
  }

  parsed_block::mark bad_mark() const noexcept {
    return policy_ == error_policy::stop   ? parsed_block::mark::stop
           : policy_ == error_policy::skip ? parsed_block::mark::skipped
                                           : parsed_block::mark::nan_row;
  }

  /// The reading thread: fills blocks until the end of input or a fatal problem; hands a
  /// partial block over when the input stalls or after max_hold.
  void produce() noexcept {
    try {
      line_reader<fd_source> reader(fd_source{in_.fd});
      std::string_view line;
      bool header_pending = o_.header;
      parsed_block* b = free_.pop();
      while (b != nullptr) {
        b->n = 0;
        b->converted = false;
        b->last = false;
        b->fatal_code = 0;
        bool done = false;
        const auto started = std::chrono::steady_clock::now();
        while (!done && b->n < block_records) {
          if (b->n > 0 && !reader.has_buffered_line() &&
              (would_block(in_.fd) || std::chrono::steady_clock::now() - started >= max_hold)) {
            break;  // hand over what we have before waiting for more input
          }
          const auto st = reader.next(line);
          if (st == line_reader<fd_source>::status::eof) {
            done = true;
            break;
          }
          if (st == line_reader<fd_source>::status::read_error) {
            b->fatal_code = exit_io;
            b->fatal_message =
                "read error on " + in_.display() + ": " + errno_text(reader.error_number());
            done = true;
            break;
          }
          const std::uint64_t ln = reader.line_number();
          const std::size_t k = b->n;
          double* dst = b->in.data() + k * io_.in_fields;
          if (st == line_reader<fd_source>::status::too_long) {
            header_pending = false;
            // One bad record: under skip or nan the reader has skipped to the next newline.
            const std::string msg = "line " + std::to_string(ln) +
                                    ": longer than 1 MiB; is this a text file of records?";
            if (policy_ == error_policy::stop) {
              b->fatal_code = exit_usage;
              b->fatal_message = msg;
              done = true;
              break;
            }
            std::fill(dst, dst + io_.in_fields, 0.0);
            b->lines[k] = ln;
            b->marks[k] = bad_mark();
            b->messages[k] = msg;
            ++b->n;
            continue;
          }
          if (header_pending) {
            header_pending = false;
            continue;
          }
          if (is_skippable(line)) {
            continue;
          }
          const parse_result pr = parse_record(line, io_.in_fields, dst);
          b->lines[k] = ln;
          b->marks[k] = parsed_block::mark::ok;
          if (pr.ok()) {
            reduce_degree_fields(line, dst, io_);
          } else {
            b->messages[k] = "line " + std::to_string(ln) +
                             (pr.status == parse_status::binary ? ": " : ", ") +
                             describe(pr, io_.in_fields, io_.in_names);
            std::fill(dst, dst + io_.in_fields, 0.0);
            b->marks[k] = bad_mark();
            if (policy_ == error_policy::stop) {
              ++b->n;
              done = true;
              break;
            }
          }
          ++b->n;
        }
        b->last = done;
        // The conversion goes to whichever thread has time for it: here while the formatting
        // thread is behind (blocks wait for it), there while it is waiting for this one.
        if (io_.rows_hold_results && !full_.empty()) {
          convert(*b);
        }
        full_.push(b);
        if (done) {
          return;
        }
        b = free_.pop();
      }
    } catch (...) {  // std::bad_alloc: stop the consumer, which reports it
      producer_failed_.store(true);
      full_.cancel();
    }
  }

  void note_error(const std::string& msg) {
    ++errors_;
    if (errors_ <= 10) {
      std::cerr << "quatregion: " << msg << '\n';
    } else if (errors_ == 11) {
      std::cerr << "quatregion: (further bad records not shown)\n";
    }
  }

  /// A bad record under the policy: stop (exit 2), skip, or a NaN row.
  void bad_record(const std::string& msg, output_writer& w) {
    if (policy_ == error_policy::stop) {
      static_cast<void>(w.flush());
      check_write(w, out_);
      throw cli_error{exit_usage, msg};
    }
    note_error(msg);
    if (policy_ == error_policy::nan) {
      format_nan_row(io_, f_, o_.status, w);
      w.put('\n');
    }
  }

  /// Converts the block's records (one call: the batch step) into its rows.
  void convert(parsed_block& b) const {
    const auto n = static_cast<std::ptrdiff_t>(b.n);
    std::fill(b.rows.begin(), b.rows.begin() + n, row{});
    for (std::size_t i = 0; i < b.n; ++i) {
      b.rows[i].slot = i;
    }
    if (b.n > 0) {
      io_.convert(b.in.data(), b.n, b.rows.data());
    }
    b.converted = true;
  }

  /// Converts the block if the reading thread has not, then formats it in input order.
  void consume(parsed_block& b, output_writer& w) {
    const std::size_t n = b.n;
    if (n == 0) {
      return;
    }
    if (!b.converted) {
      convert(b);
    }
    for (std::size_t i = 0; i < n; ++i) {
      if (b.marks[i] != parsed_block::mark::ok) {
        bad_record(b.messages[i], w);
        continue;
      }
      const row& r = b.rows[i];
      if (!r.ok()) {
        bad_record("line " + std::to_string(b.lines[i]) + ": " + row_error_text(r), w);
        continue;
      }
      if (!put_row(r, io_, f_, false, o_.status, w)) {
        bad_record("line " + std::to_string(b.lines[i]) + ": " + std::string(nonfinite_message), w);
        continue;
      }
      w.put('\n');
    }
  }

  const io_options& o_;
  const command_io& io_;
  format f_;
  error_policy policy_;
  std::array<parsed_block, 3> blocks_{};
  block_queue free_;
  block_queue full_;
  std::uint64_t errors_{0};
  std::atomic<bool> producer_failed_{false};
  std::thread* reader_{nullptr};  ///< the reading thread, while run() is active
  input_file in_{};
  output_file out_{};
};

}  // namespace

error_policy parse_policy(const std::string& name) {
  if (name == "stop") return error_policy::stop;
  if (name == "skip") return error_policy::skip;
  if (name == "nan") return error_policy::nan;
  throw cli_error{exit_usage, "--on-error \"" + printable(name) + "\": use stop, skip or nan"};
}

int run_command(const io_options& o, const command_io& io) {
  static_cast<void>(parse_policy(o.on_error));  // validate before any output
  static_cast<void>(record_format(o.format_name, o.values.empty() ? false : true));
  if (!o.values.empty()) {
    return run_values(o, io);
  }
  stream_runner s(o, io);
  return s.run();
}

}  // namespace quatregion::cli
