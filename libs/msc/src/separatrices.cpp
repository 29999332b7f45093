// Tracing of gradient paths (V-paths) in a discrete gradient.
#include "specquad/msc/morse_smale_complex.hpp"

namespace specquad::msc {

std::vector<int> descend(const MeshComplex& c, const DiscreteGradient& g, int v) {
  std::vector<int> path{v};
  while (g.vertex_edge[v] >= 0) {
    v = c.other_vertex(g.vertex_edge[v], v);
    path.push_back(v);
  }
  return path;
}

std::vector<int> ascend(const MeshComplex& c, const DiscreteGradient& g, int f) {
  std::vector<int> path{f};
  while (g.face_edge[f] >= 0) {
    const int next = c.other_face(g.face_edge[f], f);
    if (next < 0) break;  // cannot happen: edges paired with faces are never on the boundary
    f = next;
    path.push_back(f);
  }
  return path;
}

}  // namespace specquad::msc
