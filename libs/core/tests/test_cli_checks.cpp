#include <catch2/catch.hpp>

#include <cmath>

#include "specquad/core/cli_checks.hpp"

namespace cli = specquad::cli;

namespace {

/// The message CLI11 gives for `value` of an option checked by `check` ("" if accepted).
std::string parse_error(const CLI::Validator& check, const std::string& value) {
  CLI::App app{"test", "test"};
  double x = 0.0;
  app.add_option("--x", x, "x")->check(check);
  try {
    app.parse(std::vector<std::string>{value, "--x"});  // reversed: CLI11 pops from the back
  } catch (const CLI::ParseError& e) {
    return e.what();
  }
  return "";
}

}  // namespace

TEST_CASE("an interval's text names its ends, whether they are included, and the unit", "[core]") {
  CHECK(cli::Interval{0, 180, true, false, "degrees"}.text() == "in [0, 180) degrees");
  CHECK(cli::Interval{0, 10, false, true, ""}.text() == "in (0, 10]");
  CHECK(cli::positive().get_description() == "> 0");
  CHECK(cli::at_least(3, "vertices").get_description() == ">= 3");
  CHECK(cli::Interval{3, INFINITY, true, false, "vertices"}.text() == ">= 3 vertices");
  CHECK(cli::negative().get_description() == "< 0");
  CHECK(cli::non_negative().get_description() == ">= 0");
  CHECK(cli::closed(1, 1000000).get_description() == "in [1, 1000000]");
  CHECK(cli::closed(1e-12, 1e12).get_description() == "in [1e-12, 1e+12]");
}

TEST_CASE("a range check accepts the interval and names the range otherwise", "[core]") {
  const CLI::Validator angle = cli::closed_open(0, 180, "degrees");
  CHECK(parse_error(angle, "0") == "");
  CHECK(parse_error(angle, "179.5") == "");
  CHECK(parse_error(angle, "180") == "--x: 180 is out of range: must be in [0, 180) degrees");
  CHECK(parse_error(angle, "-1") == "--x: -1 is out of range: must be in [0, 180) degrees");
  CHECK(parse_error(angle, "nan") == "--x: nan is out of range: must be in [0, 180) degrees");
  CHECK(parse_error(angle, "abc") == "--x: 'abc' is not a number");
  CHECK(parse_error(cli::positive(), "0") == "--x: 0 is out of range: must be > 0");
  CHECK(parse_error(cli::positive(), "inf") == "--x: inf is out of range: must be > 0");
  CHECK(parse_error(cli::positive(), "1e-12") == "");
  CHECK(parse_error(cli::negative(), "-2000") == "");
  CHECK(parse_error(cli::negative(), "0") == "--x: 0 is out of range: must be < 0");
}
