#pragma once
// The shared top of every executable: CLI11 parsing, --quiet/--verbose, and the mapping of
// exceptions to one error line and an exit status (errors.hpp).

#include <functional>
#include <optional>
#include <string>

#include <CLI/CLI.hpp>

namespace specquad {

/// Adds the options every executable has (--quiet, --verbose, --version) to `app`.
void add_common_options(CLI::App& app);

/// Parses argv with `app` and applies the common options. Returns the exit status if the program
/// is done: 0 after --help or --version, 2 after one line "<program>: error: <message> (see
/// --help)" on stderr for a command-line error (CLI11's messages name the option and, for a
/// range check, the allowed values); nothing if it should go on.
std::optional<int> parse_command_line(CLI::App& app, int argc, char** argv);

/// Runs `body` and returns its exit status: 0, or for an exception one line "<program>: error:
/// <message>" on stderr and 2/3/4 (errors.hpp; 3 for out of memory).
int run_reporting_errors(const std::string& program, const std::function<void()>& body);

/// Restarts the program (execv of /proc/self/exe with the same argv) with
/// GLIBC_TUNABLES=glibc.malloc.hugetlb=1 (plus settings that keep freed memory in the heap for
/// reuse: see kHugePageTunable), so that malloc asks for transparent huge pages; does
/// nothing (returns) if GLIBC_TUNABLES is already set, even empty (the way to opt out, e.g. under
/// valgrind), or if the kernel's THP setting is not "madvise". With one_blas_thread the restarted
/// program also gets OPENBLAS_NUM_THREADS=1 if it was unset (stages: the thread count they use
/// anyway, now without OpenBLAS's spinning worker thread). Call it first in main.
void restart_with_huge_pages(char** argv, bool one_blas_thread);

/// restart_with_huge_pages, parse_command_line, then OpenBLAS on one thread (unless
/// OPENBLAS_NUM_THREADS is set), then run_reporting_errors(body); returns the exit status. Every
/// stage's main is this one call.
int stage_main(CLI::App& app, int argc, char** argv, const std::function<void()>& body);

/// The command line as one shell-quoted string (for manifests).
std::string command_line(int argc, char** argv);

}  // namespace specquad
