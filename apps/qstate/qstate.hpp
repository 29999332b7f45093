#pragma once
// The three subcommands of qstate, each reading one state directory.

#include <filesystem>

#include "specquad/store/state.hpp"

namespace specquad::qstate {

/// Prints a readable summary of the state at `dir` to stdout.
void print_info(const std::filesystem::path& dir);

/// Re-hashes outputs and inputs of `dir`; prints "ok: N files verified", or one line per
/// mismatch and then throws InvalidInput (exit status 2).
void verify(const std::filesystem::path& dir);

/// Writes the state's mesh and its per-vertex / per-face arrays to `out` (VTK XML .vtu).
void export_vtu(const std::filesystem::path& dir, const std::filesystem::path& out);

/// For an msc state: also writes OUT's siblings <stem>.nodes.vtu and <stem>.arcs.vtu. Returns
/// false (and writes nothing) for other states.
bool export_msc_extras(const store::StateReader& state, const std::filesystem::path& out);

}  // namespace specquad::qstate
