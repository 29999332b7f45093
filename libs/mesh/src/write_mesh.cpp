// Our own small OBJ / OFF / ASCII PLY writers: 17 significant digits (exact round trip through
// any correct reader), '\n' line ends, no locale dependence, same bytes for the same mesh.

#include <charconv>
#include <fstream>
#include <string>

#include "specquad/core/errors.hpp"
#include "specquad/mesh/mesh_io.hpp"

namespace specquad::mesh {

namespace {

/// x with 17 significant digits, like printf("%.17g") but independent of the C locale.
void append_number(std::string& out, double x) {
  char buf[32];
  const auto r = std::to_chars(buf, buf + sizeof buf, x, std::chars_format::general, 17);
  out.append(buf, r.ptr);
}

void append_int(std::string& out, long long i) {
  char buf[24];
  const auto r = std::to_chars(buf, buf + sizeof buf, i);
  out.append(buf, r.ptr);
}

void check_mesh(const Eigen::MatrixXd& V, const Eigen::MatrixXi& F) {
  if (V.cols() != 3)
    throw InvalidInput("mesh writer: V has " + std::to_string(V.cols()) + " columns (expected 3)");
  if (F.rows() > 0 && F.cols() != 3 && F.cols() != 4)
    throw InvalidInput("mesh writer: F has " + std::to_string(F.cols()) +
                       " columns (expected 3 for triangles or 4 for quads)");
  for (Eigen::Index f = 0; f < F.rows(); ++f)
    for (Eigen::Index k = 0; k < F.cols(); ++k)
      if (F(f, k) < 0 || F(f, k) >= V.rows())
        throw InvalidInput("mesh writer: face " + std::to_string(f) + " refers to vertex " +
                           std::to_string(F(f, k)) + ", but there are " + std::to_string(V.rows()) +
                           " vertices");
}

/// "x y z\n" for vertex v, after `prefix`.
void append_vertex(std::string& out, const char* prefix, const Eigen::MatrixXd& V, Eigen::Index v) {
  out += prefix;
  for (int c = 0; c < 3; ++c) {
    if (c > 0) out += ' ';
    append_number(out, V(v, c));
  }
  out += '\n';
}

/// The indices of face f (plus `offset`), after `prefix`, separated by spaces.
void append_face(std::string& out, const char* prefix, const Eigen::MatrixXi& F, Eigen::Index f,
                 int offset) {
  out += prefix;
  for (Eigen::Index k = 0; k < F.cols(); ++k) {
    if (k > 0) out += ' ';
    append_int(out, static_cast<long long>(F(f, k)) + offset);
  }
  out += '\n';
}

std::string obj_text(const Eigen::MatrixXd& V, const Eigen::MatrixXi& F) {
  std::string out;
  for (Eigen::Index v = 0; v < V.rows(); ++v) append_vertex(out, "v ", V, v);
  for (Eigen::Index f = 0; f < F.rows(); ++f) append_face(out, "f ", F, f, 1);
  return out;
}

std::string off_text(const Eigen::MatrixXd& V, const Eigen::MatrixXi& F) {
  std::string out = "OFF\n" + std::to_string(V.rows()) + " " + std::to_string(F.rows()) + " 0\n";
  const std::string corners = std::to_string(F.cols()) + " ";
  for (Eigen::Index v = 0; v < V.rows(); ++v) append_vertex(out, "", V, v);
  for (Eigen::Index f = 0; f < F.rows(); ++f) append_face(out, corners.c_str(), F, f, 0);
  return out;
}

std::string ply_text(const Eigen::MatrixXd& V, const Eigen::MatrixXi& F) {
  std::string out = "ply\nformat ascii 1.0\nelement vertex " + std::to_string(V.rows()) +
                    "\nproperty double x\nproperty double y\nproperty double z\nelement face " +
                    std::to_string(F.rows()) +
                    "\nproperty list uchar int vertex_indices\nend_header\n";
  const std::string corners = std::to_string(F.cols()) + " ";
  for (Eigen::Index v = 0; v < V.rows(); ++v) append_vertex(out, "", V, v);
  for (Eigen::Index f = 0; f < F.rows(); ++f) append_face(out, corners.c_str(), F, f, 0);
  return out;
}

}  // namespace

std::string mesh_to_string(MeshFormat format, const Eigen::MatrixXd& V, const Eigen::MatrixXi& F) {
  check_mesh(V, F);
  switch (format) {
    case MeshFormat::Obj:
      return obj_text(V, F);
    case MeshFormat::Off:
      return off_text(V, F);
    case MeshFormat::Ply:
      return ply_text(V, F);
    case MeshFormat::Stl:
      break;
  }
  throw InvalidInput("mesh writer: STL output is not supported (use .obj, .off or .ply)");
}

void write_mesh(const std::filesystem::path& file, const Eigen::MatrixXd& V,
                const Eigen::MatrixXi& F) {
  const MeshFormat format = mesh_format_from_path(file);
  if (format == MeshFormat::Stl)
    throw InvalidInput(file.string() + ": STL output is not supported (use .obj, .off or .ply)");
  const std::string text = mesh_to_string(format, V, F);
  std::ofstream out(file, std::ios::binary | std::ios::trunc);
  if (!out) throw IoError(file.string() + ": cannot open for writing");
  out.write(text.data(), static_cast<std::streamsize>(text.size()));
  out.close();
  if (!out) throw IoError(file.string() + ": write failed");
}

}  // namespace specquad::mesh
