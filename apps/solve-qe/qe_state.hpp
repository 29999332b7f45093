#pragma once
// How solve-qe reads an ops state and lays out a qe state (array and metric names are part of the
// contract: docs/DESIGN.md, "The qe state"; schemas/solve-qe.schema.json).

#include <optional>

#include "specquad/qe/quasi_eigenfunction.hpp"
#include "specquad/store/state.hpp"

namespace specquad::qe {

/// The problem in an ops state (L, W, mass, B, C; lambda from its metrics unless `lambda` is
/// given). Throws InvalidInput naming the state if it is not a build-operators state or an
/// array is missing or malformed.
QeProblem read_ops_state(const store::StateReader& ops, std::optional<double> lambda);

/// The manifest "parameters" object: one key per option (lambda null when taken from the ops
/// state).
store::Json parameters_json(const QeOptions& o, std::optional<double> lambda);

/// Writes f.npy into `state` and fills its metrics (the solve's, plus n_constraints and
/// n_dropped_constraints copied from the ops state).
void write_qe_state(const QeResult& r, const QeProblem& p, const store::StateReader& ops,
                    store::StateWriter& state);

}  // namespace specquad::qe
