#pragma once
// Internal: the cells of the complex from cutting the triangles' barycentric subdivision along
// the arcs (ms_cells.cpp).
#include "specquad/msc/morse_smale_complex.hpp"

namespace specquad::msc::detail {

/// Fills complex.cells from its nodes, arcs, vertex_minimum and face_maximum.
void build_cells(const MeshComplex& c, const DiscreteGradient& g, MorseSmaleComplex& msc);

}  // namespace specquad::msc::detail
