#pragma once
// Whole-number command-line options: what a user may type for a count, a
// limit or an index.
//
// The help texts write large defaults with an exponent ("default 5e7"), so
// an option must take that notation back: "5e7" and "2.5e8" are the whole
// numbers 50000000 and 250000000. Anything whose value is not a whole number
// ("1.5", "1e-3", "lots") or lies outside the option's range is refused with
// one message saying what is allowed, exit status 2 (CLI11's ValidationError).
#include <CLI/CLI.hpp>
#include <cstdint>
#include <string>
#include <string_view>

namespace viabot::cli {

enum class WholeNumberParse { kWhole, kNotANumber, kNotWhole, kBeyondInt64 };

/// Reads `text` as a decimal whole number, with an optional sign, fraction
/// and exponent (`[+-]digits[.digits][(e|E)[+-]digits]`), exactly: its value
/// must be an integer in decimal arithmetic, not after rounding to a double.
/// Sets `value` when the answer is kWhole.
WholeNumberParse parse_whole_number(std::string_view text, std::int64_t& value);

/// A CLI11 transform for an integer option: refuses what parse_whole_number()
/// refuses and values outside [min, max], and hands CLI11 the plain decimal
/// digits of the rest.
CLI::Validator whole_number(std::int64_t min, std::int64_t max);

}  // namespace viabot::cli
