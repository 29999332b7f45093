#pragma once
// The project's small exception hierarchy and the one place that maps it to exit codes.
//
// Libraries throw; apps catch in stage_main (stage_main.hpp). Messages are one line that names the
// thing at fault (a file, a line, an element, a parameter) and what is wrong with it.

#include <stdexcept>
#include <string>

namespace specquad {

/// Base of every error this project throws on purpose.
class Error : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// The user's input cannot be used: a missing or malformed file, NaN coordinates, an out-of-range
/// parameter, a state whose files changed since they were written. Exit status 2.
class InvalidInput : public Error {
 public:
  using Error::Error;
};

/// The input's topology is not what the algorithm needs (non-manifold edges or vertices, ...).
/// It is bad input too: exit status 2.
class TopologyError : public InvalidInput {
 public:
  using InvalidInput::InvalidInput;
};

/// Numerical failure: a singular system, a factorisation that failed, no critical points.
/// The message says which number went wrong and what to change. Exit status 3.
class SolverError : public Error {
 public:
  using Error::Error;
};

/// The file system refused: cannot create, write or rename. Exit status 4.
class IoError : public Error {
 public:
  using Error::Error;
};

/// Exit statuses of every executable.
enum ExitCode : int {
  kExitOk = 0,
  kExitBadInput = 2,
  kExitNumerical = 3,
  kExitIo = 4,
  kExitInternal = 70,
};

/// The exit status for an exception caught at the top of an app (2, 3, 4, or 70 for a bug).
int exit_code_for(const std::exception& e);

}  // namespace specquad
