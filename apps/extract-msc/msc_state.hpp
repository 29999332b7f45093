#pragma once
// Reading what extract-msc needs (f from a qe or vib state, mesh and curves from the prep state
// upstream) and laying out the msc state (docs/DESIGN.md, "The msc state").

#include "specquad/msc/msc_geometry.hpp"
#include "specquad/store/state.hpp"

namespace specquad::msc {

struct MscInput {
  Eigen::MatrixXd V;
  MeshComplex complex;
  Eigen::VectorXd f;
};

/// f from `qe` (a solve-qe or enhance-vibration state) and the mesh from its prep state.
MscInput read_msc_input(const store::StateReader& qe, const store::StateReader& prep);

/// Writes nodes, arcs, cells, labels, f and layout.obj, and the metrics; warns of a degenerate
/// layout (far fewer cells than `target_quads`, prep's; 0 if unknown, or a node of many arcs).
void write_msc_state(const MscInput& in, const MorseSmaleComplex& msc, double target_quads,
                     store::StateWriter& state);

}  // namespace specquad::msc
