#pragma once
// The shared top of every executable: CLI11 parsing, --quiet/--verbose, and the mapping of
// exceptions to one error line and an exit status (errors.hpp).

#include <functional>
#include <string>

#include <CLI/CLI.hpp>

namespace specquad {

/// Adds the options every executable has (--quiet, --verbose, --version) to `app`.
void add_common_options(CLI::App& app);

/// Parses argv with `app`, applies the common options, runs `body`, and returns the exit status.
/// Any exception becomes one line "<program>: error: <message>" on stderr and status 2/3/4
/// (errors.hpp); a command-line error names the option and the allowed values, status 2.
int stage_main(CLI::App& app, int argc, char** argv, const std::function<void()>& body);

/// The command line as one shell-quoted string (for manifests).
std::string command_line(int argc, char** argv);

}  // namespace specquad
