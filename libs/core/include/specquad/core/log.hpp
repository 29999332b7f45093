#pragma once
// Messages to the user on stderr. One line each; --quiet keeps only warnings and errors,
// --verbose adds detail lines.

#include <string>

namespace specquad {

enum class Verbosity { Quiet = 0, Normal = 1, Verbose = 2 };

/// Sets the process-wide verbosity (default Normal).
void set_verbosity(Verbosity v);
Verbosity verbosity();

/// A progress or phase line, shown unless --quiet.
void log_info(const std::string& line);
/// A detail line, shown only with --verbose.
void log_detail(const std::string& line);
/// A warning, always shown, prefixed "warning: ".
void log_warning(const std::string& line);

}  // namespace specquad
