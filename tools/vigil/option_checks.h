// Checks of numeric command-line options with short messages: CLI11's
// PositiveNumber accepts nan and prints its range as a 309-digit number.
#ifndef VIGIL_TOOLS_VIGIL_OPTION_CHECKS_H_
#define VIGIL_TOOLS_VIGIL_OPTION_CHECKS_H_

#include <CLI/CLI.hpp>
#include <cstdint>

namespace vigil::cli {

// A finite number > 0 (or >= 0 when `zero_allowed`).
CLI::Validator FiniteNumber(bool zero_allowed);

// An integer in [lo, hi].
CLI::Validator IntegerIn(long long lo, long long hi);

// A byte count: digits with an optional fraction and unit (B; K or KB =
// 1000, Ki or KiB = 1024; likewise M, G, T; any case), from 1 byte to 2^62
// bytes.  Rewrites the option's text to the integer, or fails: no
// sign, so -1 is not 2^64 - 1.
CLI::Validator ByteSize();

}  // namespace vigil::cli

#endif  // VIGIL_TOOLS_VIGIL_OPTION_CHECKS_H_
