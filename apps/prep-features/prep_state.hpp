#pragma once
// How a PreparedSurface is laid out as a prep state (array names are part of the contract:
// docs/DESIGN.md, "The prep state").

#include "specquad/prep/prepare_surface.hpp"
#include "specquad/store/state.hpp"

namespace specquad::prep {

/// The manifest "parameters" object: one key per PrepOptions field, plus mesh and features paths.
store::Json parameters_json(const PrepOptions& o, const std::string& mesh_path,
                            const std::string& features_path);

/// Writes every array of `s` into `state` and fills its metrics.
void write_prep_state(const PreparedSurface& s, store::StateWriter& state);

}  // namespace specquad::prep
