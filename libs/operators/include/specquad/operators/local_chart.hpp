#pragma once
// Local planar charts around each vertex: geodesic polar coordinates of the one-ring (angles
// scaled to the vertex's angle sum), grown ring by ring by unfolding triangles across their edges.
// The unfolding is intrinsic, so a neighbourhood that straddles a sharp feature lands flat in one
// chart (paper Fig. 5b).

#include <vector>

#include <Eigen/Core>

namespace specquad::operators {

/// The one-ring of a vertex in face order: faces (v, ring[k], ring[k+1]) are the incident faces,
/// counter-clockwise. A boundary vertex's ring starts and ends at its two boundary neighbours
/// (ring.size() = faces + 1); an interior ring is cyclic (ring.size() = faces).
struct VertexFan {
  std::vector<int> ring;
  std::vector<int> faces;      ///< faces[k] = (v, ring[k], ring[k+1 mod size])
  std::vector<double> angles;  ///< tip angle of faces[k] at v, radians
  bool boundary = false;
  double angle_sum() const;
};

/// Ordered fans of every vertex of a manifold, consistently oriented mesh V (#V x 3), F (#F x 3).
/// Throws TopologyError if a vertex's faces do not form a single fan.
std::vector<VertexFan> vertex_fans(const Eigen::MatrixXd& V, const Eigen::MatrixXi& F);

/// How the one-ring's angles are scaled: to 2 pi around interior vertices, to pi at smooth
/// boundary vertices, not at all at boundary corners (whose true angle matters).
enum class AngleScaling { FullTurn, HalfTurn, None };

/// A vertex's neighbourhood flattened into the plane. vertices[0] is the centre at (0,0); the
/// u axis points at the first ring vertex. Coordinates are in the mesh's length units.
struct LocalChart {
  std::vector<int> vertices;
  std::vector<Eigen::Vector2d> uv;
  int rings = 1;             ///< neighbourhood depth (1 = one-ring)
  double angle_scale = 1.0;  ///< factor applied to the one-ring's tip angles
  /// Position of mesh vertex v in the chart; throws if v is not in it.
  Eigen::Vector2d position_of(int v) const;
  /// Index of v in `vertices`, or -1.
  int index_of(int v) const;
};

/// Vertex positions and faces one row per vertex or face, contiguous: building a chart reads a
/// face's three corners and their positions together (in Eigen's default column-major layout
/// each is three cache lines apart).
using RowPositions = Eigen::Matrix<double, Eigen::Dynamic, 3, Eigen::RowMajor>;
using RowFaces = Eigen::Matrix<int, Eigen::Dynamic, 3, Eigen::RowMajor>;

/// What a chart needs: positions, faces and, for each vertex, its fan (incident faces, ring).
struct ChartMesh {
  const RowPositions* V = nullptr;
  const RowFaces* F = nullptr;
  const std::vector<VertexFan>* fans = nullptr;
};

/// The chart of vertex v with `rings` rings (>= 1). Vertices of outer rings that no triangle
/// unfolding reaches are left out.
LocalChart local_chart(const ChartMesh& mesh, int v, int rings, AngleScaling scaling);

/// `chart` (as local_chart made it) with one more ring: the same as local_chart with rings + 1,
/// without building the inner rings again.
LocalChart grown_chart(const ChartMesh& mesh, const LocalChart& chart);

}  // namespace specquad::operators
