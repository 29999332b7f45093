#pragma once
// A quad as four vertex ids, read from and written to a QuadMesh row, for the steps that edit the
// layout's connectivity (remove_doublets, rotate_singularities).

#include <algorithm>
#include <array>

#include "specquad/quadmesh/quad_mesh.hpp"

namespace specquad::subdivide::detail {

using Quad = std::array<int, 4>;

/// Row q of m.Q.
inline Quad quad_row(const quadmesh::QuadMesh& m, int q) {
  return {m.Q(q, 0), m.Q(q, 1), m.Q(q, 2), m.Q(q, 3)};
}

/// Sets row q of m.Q to `quad`.
inline void set_quad_row(quadmesh::QuadMesh& m, int q, const Quad& quad) {
  for (int k = 0; k < 4; ++k) m.Q(q, k) = quad[k];
}

/// Quad q with its corners rotated so that v comes first (v must be a corner of q).
inline Quad starting_at(const Quad& q, int v) {
  Quad r = q;
  std::rotate(r.begin(), std::find(r.begin(), r.end(), v), r.end());
  return r;
}

}  // namespace specquad::subdivide::detail
