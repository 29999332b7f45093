#pragma once
// The quality report of a quad mesh against its input surface: every figure of
// docs/QUALITY.md in one struct, and its JSON form.

#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "specquad/quadmesh/quad_mesh.hpp"
#include "specquad/report/element_shape.hpp"
#include "specquad/report/feature_alignment.hpp"
#include "specquad/report/hausdorff_distance.hpp"
#include "specquad/report/polygon_mesh.hpp"
#include "specquad/report/size_fidelity.hpp"
#include "specquad/report/surface_reference.hpp"
#include "specquad/report/valence.hpp"

namespace specquad::report {

/// Every figure of the report.
struct QualityReport {
  int n_vertices = 0;
  int n_quads = 0;
  int n_non_quads = 0;  ///< faces that are not quads (only when read from a foreign file)
  bool pure_quad = true;
  ValenceFigures valence;
  ShapeFigures shape;
  DistanceFigures distance;
  AlignmentFigures alignment;
  SizeFigures size;
  std::vector<std::pair<std::string, double>> timings;  ///< seconds per figure group
};

/// The report of `quads` (input coordinates) against `input` (the same coordinates).
/// `non_quads` are further faces of a quad-dominant mesh (indices into quads.V): counted, part of
/// the valence and the distance surface and of the edges curves may align with, but not of the
/// shape and size figures. Deterministic. Throws InvalidInput if either mesh is malformed.
QualityReport quality_report(const quadmesh::QuadMesh& quads, const SurfaceReference& input,
                             const Polygons& non_quads = {});

/// The report as the "metrics" object of report.json (snake_case keys, units in the names;
/// NaN/infinite values become null).
nlohmann::ordered_json to_json(const QualityReport& r);

/// The headline figures as a human-readable table (several lines, each ending in '\n').
std::string summary_table(const QualityReport& r);

}  // namespace specquad::report
