#pragma once
// The prep-features stage as a library call: clean the input, normalise it into [-1,1]^3, find
// boundary and feature curves, evaluate the density r, choose lambda, and refine the mesh where it
// is too coarse for the target quad size. No files are read here except the density or sizing file
// a density spec names.

#include <array>
#include <optional>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "specquad/core/phase_timer.hpp"
#include "specquad/features/density.hpp"
#include "specquad/features/feature_graph.hpp"
#include "specquad/features/prune_features.hpp"
#include "specquad/features/refine.hpp"
#include "specquad/features/symmetry_seams.hpp"
#include "specquad/features/thin_corners.hpp"
#include "specquad/mesh/clean_mesh.hpp"
#include "specquad/mesh/normalise.hpp"

namespace specquad::prep {

/// Options of prep-features; every field is a flag of the same name (underscores for dashes)
/// and a key of the manifest's "parameters".
struct PrepOptions {
  bool repair = false;                ///< --repair
  double feature_angle = 30.0;        ///< --feature-angle, degrees; 0 disables
  double corner_angle = 40.0;         ///< --corner-angle, degrees
  double min_fragment_length = 0.05;  ///< --min-fragment-length, normalised units
  double min_feature_quads = 1.0;     ///< --min-feature-quads, local quad edges; 0 keeps all
  double corner_window = 0.5;  ///< --corner-window, local quad edges; 0 keeps every angle corner
  double min_feature_separation = 0.05;  ///< --min-feature-separation, local quad edges; 0 off
  double min_region_quads = 0.5;         ///< --min-region-quads, local quad areas; 0 off
  bool tube_seams = true;                ///< --tube-seams / --no-tube-seams (symmetry_seams.hpp)
  bool disk_seams = true;                ///< --disk-seams / --no-disk-seams (symmetry_seams.hpp)
  /// --layout-levels: "auto" plans Catmull-Clark levels K (lambda for 1/4^K of the quads), one
  /// from kLayoutLevelMinQuads asked on and one more at every factor 4, as far as the coarser
  /// layout keeps every curve, corner and part; "0" never (docs/DESIGN.md "Layout levels")
  std::string layout_levels = "auto";
  std::string density = "uniform";     ///< --density spec (features::parse_density_spec)
  std::optional<double> lambda;        ///< --lambda, negative
  std::optional<double> target_quads;  ///< --target-quads, positive
  /// --refine: auto (remesh first if more than kSliverAreaFraction of the area is in
  /// triangles with an angle below kSliverAngleDeg, then bisect), bisect, remesh (always
  /// remesh first) or none
  std::string refine = "auto";
  double refine_mu = 0.25;                ///< --refine-mu
  std::int64_t max_vertices = 4'000'000;  ///< --max-vertices, refinement limit
};

/// --refine auto remeshes a mesh with more than this fraction of its area in triangles with an
/// angle below kSliverAngleDeg degrees (docs/DESIGN.md "Remeshing slivers").
inline constexpr double kSliverAreaFraction = 0.10;
inline constexpr double kSliverAngleDeg = 10.0;
/// --layout-levels auto plans a Catmull-Clark level from this many asked quads on, and another
/// at every further factor 4 (the layout keeps at least a quarter of this): measured on fandisk,
/// at 4,000 the layout for 1,000 refined once has 53 irregular vertices against 127 at one quad
/// per cell, at 16,000 refined twice 53 against 127 at one level (docs/DESIGN.md "Layout levels").
inline constexpr double kLayoutLevelMinQuads = 4000.0;

/// The remeshing's target edge, as a fraction of the bisection threshold at the smallest density
/// (isotropic remeshing leaves edges between 0.8 and 4/3 of its target).
inline constexpr double kRemeshEdgeFraction = 0.75;

/// Checks ranges and combinations (lambda < 0, target_quads > 0, not both, angles in [0,180),
/// mu in (0, 10], refine in {auto, bisect, remesh, none}); throws InvalidInput naming the option.
void validate(const PrepOptions& options);

/// The default quad edge, as a fraction of the bounding-box diagonal: 1/30 (the examples' chosen
/// counts: fandisk, block, rockerarm and star have quad edges of D/29-D/31).
inline constexpr double kDefaultDiagonalQuadEdges = 20.0;

/// The default quad count when neither lambda nor target_quads is given: the larger of
/// n_faces / 25 (about four input edges per quad edge, so a fine input keeps its detail) and
/// the count with quad edges of diagonal / kDefaultDiagonalQuadEdges (area / edge^2, so a
/// coarse export of a part gets the mesh its shape needs), rounded and clamped to [50, 50000].
/// area and diagonal in the same units (the normalised ones).
double default_target_quads(int n_input_faces, double area, double diagonal);

/// Everything prep-features writes.
struct PreparedSurface {
  mesh::CleanMeshReport clean_report;
  mesh::NormalisingTransform transform;  ///< input -> normalised
  Eigen::MatrixXd V;                     ///< #V x 3, normalised coordinates (after refinement)
  Eigen::MatrixXi F;                     ///< #F x 3
  Eigen::VectorXd r;                     ///< #V density, min 1
  Eigen::VectorXi input_vertex;          ///< #V: input file index, or -1 for refinement vertices
  features::FeatureGraph features;       ///< on the refined mesh
  features::FeatureReport feature_report;
  features::PruneReport prune_report;   ///< feature curves shorter than --min-feature-quads
  features::PruneReport close_report;   ///< feature curves within --min-feature-separation
  features::PruneReport region_report;  ///< curves closing regions below --min-region-quads
  features::CornerThinningReport corner_report;  ///< angle corners below the element size
  int n_tube_seams = 0;                          ///< seams added across tubes (symmetry_seams.hpp)
  int n_disk_seams = 0;                          ///< seams added across round disks (same)
  double lambda = 0.0;                           ///< the wave number used by later stages
  std::string lambda_source;                     ///< "lambda", "target-quads" or "default"
  double target_quads = 0.0;                     ///< the quad count lambda corresponds to
  double requested_quads = 0.0;   ///< the quad count asked for (target_quads x 4^layout_levels)
  int layout_levels = 0;          ///< Catmull-Clark levels subdivide's --levels auto applies
  double density_scale = 1.0;     ///< factor applied so min r = 1
  double density_integral = 0.0;  ///< integral of r dA on the normalised surface
  int n_input_vertices = 0;       ///< vertices in the input file
  int refined_from_vertices = 0;  ///< #V before refinement (after cleaning)
  int refined_from_faces = 0;
  std::string refine_method = "none";  ///< "bisection", "remeshing and bisection" or "none"
  double sliver_area_fraction = 0.0;   ///< area fraction in slivers before refinement
  int n_remesh_vertices = 0;           ///< #V after remeshing, before bisection (0: no remeshing)
  std::int64_t n_refine_splits = 0;
  std::int64_t n_refine_flips = 0;  ///< edges flipped after bisection (flat regions made Delaunay)
  double min_angle_before_deg = 0.0;  ///< smallest triangle angle before refinement
  double min_angle_deg = 0.0;         ///< and after
};

/// Runs the stage on a polygon soup read from `label` (used in messages). `user_edges` are the
/// --features pairs in input vertex numbering. Phases are timed into `timer` if given.
PreparedSurface prepare_surface(const mesh::PolygonSoup& soup, const std::string& label,
                                const std::vector<std::array<int, 2>>& user_edges,
                                const PrepOptions& options, PhaseTimer* timer = nullptr);

}  // namespace specquad::prep
