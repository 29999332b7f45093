#pragma once
// Range checks for numeric command-line options (CLI11 validators) whose help and error text name
// the allowed range (and, in the error, its unit), e.g. in --help
//   --feature-angle FLOAT:in [0, 180)=30
// and, for a value outside it, the one-line error (stage_main.hpp)
//   prep-features: error: --feature-angle: 200 is out of range: must be in [0, 180) degrees
// CLI11's own CLI::PositiveNumber and CLI::NonNegativeNumber print DBL_MAX in full instead.

#include <limits>
#include <string>

#include <CLI/CLI.hpp>

namespace specquad::cli {

/// An interval of allowed values; an infinite end is always open.
struct Interval {
  double lo = -std::numeric_limits<double>::infinity();
  double hi = std::numeric_limits<double>::infinity();
  bool lo_closed = true;  ///< lo itself is allowed
  bool hi_closed = true;  ///< hi itself is allowed
  std::string unit;       ///< appended to the range in messages ("degrees"); may be empty

  /// True iff x lies in the interval (false for NaN).
  bool contains(double x) const;
  /// The range as text: "[0, 180) degrees", "> 0", ">= 3 vertices", "< 0".
  std::string text() const;
};

/// The validator of an interval: accepts a number inside it, rejects anything else with
/// "<value> is out of range: must be <interval text>" (or "... is not a number"). Its
/// description (the help's type column) is the interval without the unit.
CLI::Validator in(const Interval& interval);

/// [lo, hi].
CLI::Validator closed(double lo, double hi, const std::string& unit = "");
/// [lo, hi).
CLI::Validator closed_open(double lo, double hi, const std::string& unit = "");
/// (lo, hi].
CLI::Validator open_closed(double lo, double hi, const std::string& unit = "");
/// (lo, hi).
CLI::Validator open(double lo, double hi, const std::string& unit = "");
/// [lo, inf).
CLI::Validator at_least(double lo, const std::string& unit = "");
/// (0, inf).
CLI::Validator positive(const std::string& unit = "");
/// [0, inf).
CLI::Validator non_negative(const std::string& unit = "");
/// (-inf, 0).
CLI::Validator negative(const std::string& unit = "");

}  // namespace specquad::cli
