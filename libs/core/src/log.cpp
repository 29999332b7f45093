#include "specquad/core/log.hpp"

#include <cstdio>

namespace specquad {
namespace {
Verbosity g_verbosity = Verbosity::Normal;
}

void set_verbosity(Verbosity v) {
  g_verbosity = v;
}
Verbosity verbosity() {
  return g_verbosity;
}

void log_info(const std::string& line) {
  if (g_verbosity >= Verbosity::Normal) std::fprintf(stderr, "%s\n", line.c_str());
}

void log_detail(const std::string& line) {
  if (g_verbosity >= Verbosity::Verbose) std::fprintf(stderr, "%s\n", line.c_str());
}

void log_warning(const std::string& line) {
  std::fprintf(stderr, "warning: %s\n", line.c_str());
}

}  // namespace specquad
