/// @file stream.hpp
/// The record pipeline of the `quatregion` record commands: one record from the command line,
/// or a stream from --input or stdin, through the command's block conversion to its rows.
///
/// What the driver guarantees for every command: values on the command line are one record
/// (text output by default); without values records stream from --input or stdin (csv by
/// default) in constant memory, 4096 records per block, one output line per record in input
/// order, written out after each block and whenever the input stalls (at least every 100 ms
/// while records arrive); a line over 1 MiB is one bad record; no row ever prints NaN or
/// infinity (a row that would is a bad record) except the NaN rows of --on-error nan, which
/// have the columns of a good row; exit status 0 on success, 2 for a usage error or a bad
/// record, 1 for an I/O error (docs/cli.md).
#pragma once

#include <cstddef>
#include <cstdint>
#include <functional>
#include <string_view>

#include "format.hpp"
#include "kernels.hpp"
#include "options.hpp"

namespace quatregion::cli {

/// What happens to a bad record in stream mode.
enum class error_policy : std::uint8_t { stop, skip, nan };

/// Parses --on-error; throws cli_error{2}.
[[nodiscard]] error_policy parse_policy(const std::string& name);

/// Everything the driver needs to know about a command: its input records and its rows.
struct command_io : row_format {
  std::size_t in_fields{4};
  std::string_view in_names{"w x y z"};  ///< for messages: "expected 4 numbers (w x y z)"
  /// Bit k set: field k is an angle in degrees. Such a field beyond the exact integers of a
  /// double (|a| >= 2^53) is reduced modulo 360 from its text as written (io::reduce_degrees),
  /// before the conversion reduces every angle with fmod(a, 360).
  unsigned degree_fields{0};
  /// The conversion step: n records of in_fields numbers -> n rows (rows come value-initialised).
  std::function<void(const double* in, std::size_t n, row* out)> convert;
  /// True if `convert` leaves everything the formatter prints in the rows. The reading
  /// thread then converts each block while the other thread formats the one before. False
  /// for a command that keeps side data per row slot (paper): its blocks are converted on
  /// the formatting thread, just before they are printed.
  bool rows_hold_results{true};
};

/// Runs a command over the command-line values or the input stream; returns the exit status.
/// Throws cli_error for usage errors and the first bad record under --on-error stop.
[[nodiscard]] int run_command(const io_options& o, const command_io& io);

}  // namespace quatregion::cli
