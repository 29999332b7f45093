#pragma once
// Reading the prep state build-operators needs and laying out the ops state (array names are
// part of the contract: docs/DESIGN.md, "The ops state").

#include "specquad/operators/build_operators.hpp"
#include "specquad/store/state.hpp"

namespace specquad::operators {

/// V, F, r, curve_edges, corners and lambda of a prep state (hash-checked).
OperatorInput read_prep_state(const store::StateReader& prep);

/// The manifest "parameters" object, one key per option.
store::Json parameters_json(const OperatorOptions& o);

/// Writes every operator into `state` and fills its metrics; lambda is copied from prep.
void write_ops_state(const Operators& ops, const OperatorInput& in, store::StateWriter& state);

}  // namespace specquad::operators
