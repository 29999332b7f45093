#pragma once
// Boundary and sharp feature curves of a triangle mesh, split into curves at corners
// (paper section 3.1: the curves the quad mesh must follow exactly).

#include <array>
#include <cstdint>
#include <vector>

#include <Eigen/Core>

namespace specquad::features {

/// Per-vertex tag, stored as uint8 in vertex_tag.npy.
enum class VertexTag : std::uint8_t { Interior = 0, Boundary = 1, Feature = 2, Corner = 3 };
/// Per-edge kind, stored as uint8 in curve_edge_kind.npy.
enum class CurveKind : std::uint8_t { Boundary = 0, Feature = 1 };

/// The curves of a mesh. Vertex indices refer to the mesh's V; lengths are in V's units.
struct FeatureGraph {
  Eigen::MatrixXi curve_edges;       ///< #C x 2 vertex pairs (a < b), rows sorted; boundary+feature
  std::vector<CurveKind> edge_kind;  ///< #C
  Eigen::VectorXi edge_curve;        ///< #C: curve id of each curve edge
  /// Per curve: ordered vertex chain from one end to the other; a closed curve repeats its first
  /// vertex at the end. Curves end only at corners (or close on themselves).
  std::vector<std::vector<int>> curves;
  std::vector<CurveKind> curve_kind;     ///< per curve (Boundary if any of its edges is boundary)
  std::vector<std::uint8_t> vertex_tag;  ///< #V, a VertexTag; Corner wins over Feature/Boundary
  Eigen::VectorXi vertex_curve;          ///< #V: curve id of a non-corner curve vertex, else -1
  std::vector<int> corners;              ///< corner vertices, ascending
  int n_boundary_loops = 0;

  int n_curves() const { return static_cast<int>(curves.size()); }
  int n_feature_edges() const;  ///< edges of kind Feature (not boundary)
};

/// Options of feature detection; mirrored by prep-features' flags.
struct FeatureOptions {
  /// Interior edges whose adjacent face normals differ by more than this (degrees) are sharp;
  /// 0 disables detection. --feature-angle
  double feature_angle_deg = 30.0;
  /// A curve vertex whose curve turns by more than this (degrees) is a corner. --corner-angle
  double corner_angle_deg = 40.0;
  /// Connected groups of feature edges (touching no boundary) shorter in total than this are
  /// dropped, in the mesh's units. --min-fragment-length
  double min_fragment_length = 0.05;
  /// User feature edges (mesh vertex indices), merged with the detected ones.
  std::vector<std::array<int, 2>> user_edges;
};

/// What detection found and dropped (for the manifest).
struct FeatureReport {
  int n_sharp_edges = 0;        ///< detected by angle
  int n_user_edges = 0;         ///< given by the user (after merging duplicates)
  int n_fragments_removed = 0;  ///< isolated feature fragments dropped
  int n_fragment_edges_removed = 0;
  double removed_fragment_length = 0.0;  ///< total length dropped
};

/// Detects boundary and sharp edges, merges user edges, removes tiny fragments and chains the
/// result into curves split at corners. V is #V x 3, F is #F x 3 (manifold).
/// Throws InvalidInput if a user edge is not an edge of the mesh (naming its vertices).
FeatureGraph detect_features(const Eigen::MatrixXd& V, const Eigen::MatrixXi& F,
                             const FeatureOptions& options, FeatureReport* report = nullptr);

/// Chains given curve edges (#C x 2, any order) into curves. Corners are the vertices of graph
/// degree other than 2, the vertices in `forced_corners`, vertices where a boundary and a feature
/// curve meet, and curve vertices turning by more than `corner_angle_deg` unless they are in
/// `smooth_vertices` (angle corners dropped by thin_corners). Used after refinement, where new
/// vertices are never corners.
FeatureGraph build_feature_graph(const Eigen::MatrixXd& V, const Eigen::MatrixXi& F,
                                 const Eigen::MatrixXi& curve_edges,
                                 const std::vector<CurveKind>& edge_kind,
                                 const std::vector<int>& forced_corners, double corner_angle_deg,
                                 const std::vector<int>& smooth_vertices = {});

/// Parses a feature-edge file: lines "i j" (0-based input vertex indices), '#' starts a comment,
/// blank lines ignored. Throws InvalidInput "<file>:<line>: ..." on malformed lines or indices
/// outside [0, n_input_vertices).
std::vector<std::array<int, 2>> read_feature_edges(const std::string& file, int n_input_vertices);

}  // namespace specquad::features
