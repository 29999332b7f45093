#pragma once
// Reading meshes through CGAL's readers (OBJ, OFF, PLY ascii/binary, STL ascii/binary) into a
// polygon soup, and writing triangle or quad meshes as OBJ, OFF or PLY.
// CGAL's heavy headers stay in src/read_polygon_soup.cpp.

#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

#include <Eigen/Core>

namespace specquad::mesh {

enum class MeshFormat { Obj, Off, Ply, Stl };

/// Format from the file extension (case-insensitive .obj .off .ply .stl).
/// Throws InvalidInput "<file>: unknown mesh format '.xyz' (expected .obj, .off, .ply or .stl)".
MeshFormat mesh_format_from_path(const std::filesystem::path& file);

/// Points and polygons exactly as in the file (0-based indices, not validated).
struct PolygonSoup {
  std::vector<Eigen::Vector3d> points;
  std::vector<std::vector<std::int64_t>> polygons;
};

/// Reads `file` with CGAL's reader for its format.
/// Throws InvalidInput (one line naming the file) if it is missing, empty, of unknown format, or
/// cannot be parsed; for line-based ASCII formats the message gives the first offending line
/// number ("mesh.off:17: expected 3 coordinates"). Coordinates and indices are mostly checked by
/// clean_mesh; only what CGAL's readers cannot represent or would misread is reported here:
/// non-finite numbers in ASCII files, OFF/OBJ indices out of range, non-finite binary STL
/// coordinates (NaN breaks CGAL's vertex merging). STL corners are merged by position (CGAL).
PolygonSoup read_polygon_soup(const std::filesystem::path& file);

/// Writes a mesh by extension (.obj, .off or .ply, ASCII, coordinates with 17 significant digits
/// so they round-trip exactly). F is #F x 3 (triangles) or #F x 4 (quads), 0-based.
/// Throws InvalidInput for an unsupported extension, IoError if the file cannot be written.
void write_mesh(const std::filesystem::path& file, const Eigen::MatrixXd& V,
                const Eigen::MatrixXi& F);

/// The mesh as OBJ/OFF/PLY text (same format as write_mesh), for writing into a state.
std::string mesh_to_string(MeshFormat format, const Eigen::MatrixXd& V, const Eigen::MatrixXi& F);

}  // namespace specquad::mesh
