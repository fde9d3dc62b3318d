// The command line's numeric options, checked as text before CLI11 converts them: CLI11 2.1
// saturates an out-of-range integer (99999999999999999999 becomes INT64_MAX) and wraps a
// negative one into an unsigned type (-1 becomes 2^64 - 1), and reads "nan" and "inf" as
// numbers. A failed check is a CLI::ValidationError: "--seed: expected ..., got '-1'", exit 2.
#pragma once

#include <cstdint>
#include <string>

#include <CLI/CLI.hpp>

namespace tactus::cli {

// A decimal integer from `min` to `max` (no sign for a non-negative one, no fraction, no
// exponent, no spaces).
CLI::Validator integer_from(int64_t min, int64_t max);

// A number of seconds: finite, > 0 and at most `max_s`.
CLI::Validator seconds_up_to(double max_s);

// What a parse error prints: "tactus: error: " and CLI11's message, then which --help to run
// (that of the deepest subcommand given).
std::string parse_failure(const CLI::App* app, const CLI::Error& e);

}  // namespace tactus::cli
