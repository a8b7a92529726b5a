// Checks of command-line values, run while the command line is parsed (so a bad value is exit
// 30 before anything is read or written). CLI11's own number checks let NaN through
// (NaN > 0 is false, and so is NaN < 0), read "-1" and "1e23" into an unsigned seed as
// 2^64 − 1, and print their ranges' limits in full (1.79769e+308 written out as 309 digits):
// these say what is expected in readable numbers.
#pragma once

#include <CLI/CLI.hpp>
#include <cstdint>
#include <string>

#include "tabula/common/text.hpp"

namespace tabula::cli {

/// A finite decimal number in [low, high] ("nan", "inf", "1e999" rejected). `unit` is named in
/// the message: "expected a number in [0, 1] (σ), got nan".
CLI::Validator finite_in(double low, double high, const std::string& unit = "");

/// A finite decimal number in (0, high].
CLI::Validator finite_positive(double high, const std::string& unit = "");

/// An integer written in decimal digits (an optional leading '+' only), in [low, high]:
/// "-1", "1e3", "0x10" and "3.0" are rejected.
CLI::Validator integer_in(std::uint64_t low, std::uint64_t high);

using common::readable;  ///< numbers in messages and help, as people read them

}  // namespace tabula::cli
