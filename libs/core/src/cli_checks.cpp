#include "specquad/core/cli_checks.hpp"

#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstdlib>

namespace specquad::cli {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

/// "0.25", "1e-12", "1000000" (whole numbers below 1e9 in full), "1e+12".
std::string number(double x) {
  char buffer[32];
  const bool whole = x == std::floor(x) && std::abs(x) < 1e9;
  std::snprintf(buffer, sizeof buffer, whole ? "%.0f" : "%g", x);
  return buffer;
}

/// The whole of `text` as a number; false if it is not one.
bool parse_number(const std::string& text, double& x) {
  if (text.empty()) return false;
  char* end = nullptr;
  errno = 0;
  x = std::strtod(text.c_str(), &end);
  return end == text.c_str() + text.size() && errno != ERANGE;
}

Interval make(double lo, bool lo_closed, double hi, bool hi_closed, const std::string& unit) {
  return Interval{lo, hi, lo_closed && std::isfinite(lo), hi_closed && std::isfinite(hi), unit};
}

}  // namespace

bool Interval::contains(double x) const {
  const bool above = lo_closed ? x >= lo : x > lo;
  const bool below = hi_closed ? x <= hi : x < hi;
  return above && below && std::isfinite(x);
}

std::string Interval::text() const {
  std::string s;
  if (std::isinf(hi))
    s = (lo_closed ? ">= " : "> ") + number(lo);
  else if (std::isinf(lo))
    s = (hi_closed ? "<= " : "< ") + number(hi);
  else
    s = "in " + std::string(lo_closed ? "[" : "(") + number(lo) + ", " + number(hi) +
        (hi_closed ? "]" : ")");
  return unit.empty() ? s : s + " " + unit;
}

CLI::Validator in(const Interval& interval) {
  auto check = [interval](std::string& value) -> std::string {
    double x = 0.0;
    if (!parse_number(value, x)) return "'" + value + "' is not a number";
    if (!interval.contains(x)) return value + " is out of range: must be " + interval.text();
    return "";
  };
  Interval bare = interval;  // the help's type column stays short; the option's text has the unit
  bare.unit.clear();
  return CLI::Validator(check, bare.text());
}

CLI::Validator closed(double lo, double hi, const std::string& unit) {
  return in(make(lo, true, hi, true, unit));
}
CLI::Validator closed_open(double lo, double hi, const std::string& unit) {
  return in(make(lo, true, hi, false, unit));
}
CLI::Validator open_closed(double lo, double hi, const std::string& unit) {
  return in(make(lo, false, hi, true, unit));
}
CLI::Validator open(double lo, double hi, const std::string& unit) {
  return in(make(lo, false, hi, false, unit));
}
CLI::Validator at_least(double lo, const std::string& unit) {
  return in(make(lo, true, kInf, false, unit));
}
CLI::Validator positive(const std::string& unit) {
  return in(make(0.0, false, kInf, false, unit));
}
CLI::Validator non_negative(const std::string& unit) {
  return in(make(0.0, true, kInf, false, unit));
}
CLI::Validator negative(const std::string& unit) {
  return in(make(-kInf, false, 0.0, false, unit));
}

}  // namespace specquad::cli
