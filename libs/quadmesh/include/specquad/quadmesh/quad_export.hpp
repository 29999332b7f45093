#pragma once
// File formats of the final quad mesh. Each function validates the mesh (throws InvalidInput if
// it is broken) and returns the whole file as bytes; the caller writes them, e.g. with
// StateWriter::write_file. Coordinates are the input's own (no scaling, no units change); the
// output is deterministic: the same mesh gives the same bytes.

#include <string>

#include "specquad/quadmesh/quad_mesh.hpp"

namespace specquad::quadmesh {

/// Wavefront OBJ: a comment line "# specquad quad mesh: N vertices, M quads", then one `v x y z`
/// line per vertex (17 significant digits, reads back exactly) and one `f a b c d` line per quad
/// (1-based vertex numbers, counter-clockwise as in Q). Curves and corners are not written.
std::string quad_obj(const QuadMesh& mesh);

/// ASCII PLY 1.0: element vertex with double x y z (17 significant digits) and element face with
/// a `list uchar int vertex_indices` property (0-based, as PLY wants).
std::string quad_ply(const QuadMesh& mesh);

/// VTK XML UnstructuredGrid (.vtu, ASCII) of the quads (VTK_QUAD cells) with two point arrays:
/// `curve` (Int32, vertex_curve: the curve id of a curve vertex, -1 elsewhere) and `corner`
/// (UInt8, 1 on a corner vertex, 0 elsewhere).
std::string quad_vtu(const QuadMesh& mesh);

/// Gmsh MSH 4.1 ASCII. Entities: one surface (tag 1, physical group "surface") holding every quad
/// (element type 3); one curve per curve id present in curve_edges (tags 1.. by increasing id)
/// holding its 2-node lines (type 1), each curve in its own physical group "boundary_<id>" or
/// "feature_<id>" (id: the prep curve id); one point per corner (tags 1.. by increasing vertex id)
/// holding a 1-node element (type 15), all in the physical group "corners". A curve's bounding
/// points are its corner end points (start, then end); the surface's bounding curves are the
/// boundary curves (feature curves lie inside it). Bounding boxes are those of the entity's
/// nodes (the surface's: all of V). Each node is listed
/// once, in the entity it lies on (a corner's point, else the lowest-id curve through it, else the
/// surface). Node tag = vertex id + 1; element tags: quads 1..#Q in Q's order, then the lines,
/// then the corner points.
std::string quad_msh(const QuadMesh& mesh);

/// Abaqus input (.inp): *HEADING, *NODE (id = vertex id + 1), *ELEMENT, TYPE=S4, ELSET=SURFACE
/// (id = quad index + 1), then per curve id present in curve_edges an *NSET named BOUNDARY_<id>
/// or FEATURE_<id> with the curve's nodes and an *ELSET <name>_ELEMENTS with the shells that
/// have an edge on the curve, and an *NSET CORNERS. Set data lines hold at most 16 ids; empty
/// sets are left out.
std::string quad_inp(const QuadMesh& mesh);

}  // namespace specquad::quadmesh
