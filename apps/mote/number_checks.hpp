#pragma once
// The checks every numeric command-line option goes through, in one place.
// CLI11's own Range lets NaN through (every comparison with it is false),
// reads "-1" into an unsigned option as 2^64 - 1, clamps a number past
// 2^64 - 1 to it (strtoull), and reads "010" as octal 8. These read the text
// themselves, strictly, so a value is either the number that was written or
// bad usage (exit status 2) naming the option, the rule and the value:
//   --dt: must be a finite number in [1e-06, 10], got nan

#include <cstdint>

#include <CLI/CLI.hpp>

namespace mote::cli {

/// A whole number in [min, max], in decimal digits with an optional sign.
/// The text is rewritten in its plain form (no sign, no leading zeros), so
/// that CLI11 converts exactly the number checked. Attach with ->transform().
CLI::Validator whole_number(std::int64_t min, std::uint64_t max);

/// A finite decimal number in [min, max] (no NaN, no infinity, no hex).
/// Attach with ->transform(); the text is rewritten without a leading '+'.
CLI::Validator real_number(double min, double max);

}  // namespace mote::cli
