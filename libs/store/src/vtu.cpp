// VTK XML UnstructuredGrid writer, ASCII data arrays (readable by ParaView and VTK 5.1+).

#include "specquad/store/vtu.hpp"

#include <charconv>
#include <fstream>
#include <sstream>

#include "specquad/core/errors.hpp"

namespace specquad::store {
namespace {

constexpr int kVtkVertex = 1;
constexpr int kVtkLine = 3;
constexpr int kVtkTriangle = 5;
constexpr int kVtkQuad = 9;

std::string vtk_type(DType t) {
  switch (t) {
    case DType::Float64:
      return "Float64";
    case DType::Float32:
      return "Float32";
    case DType::Int32:
      return "Int32";
    case DType::Int64:
      return "Int64";
    case DType::UInt8:
      return "UInt8";
    case DType::UInt32:
      return "UInt32";
  }
  throw std::logic_error("unknown DType");
}

std::string xml_escape(const std::string& s) {
  std::string out;
  for (const char c : s) {
    switch (c) {
      case '&':
        out += "&amp;";
        break;
      case '<':
        out += "&lt;";
        break;
      case '>':
        out += "&gt;";
        break;
      case '"':
        out += "&quot;";
        break;
      case '\'':
        out += "&apos;";
        break;
      default:
        out += c;
    }
  }
  return out;
}

/// Shortest decimal text that reads back to exactly `v` ("0.1", not "0.10000000000000001").
template <class Float>
std::string float_text(Float v) {
  char buf[64];
  const auto result = std::to_chars(buf, buf + sizeof buf, v);
  return std::string(buf, result.ptr);
}

/// Element `i` of `a` as text: shortest exact decimal for floats, plain integers otherwise.
std::string element_text(const NpyArray& a, std::int64_t i) {
  switch (a.dtype) {
    case DType::Float64:
      return float_text(a.as<double>()[i]);
    case DType::Float32:
      return float_text(a.as<float>()[i]);
    case DType::Int32:
      return std::to_string(a.as<std::int32_t>()[i]);
    case DType::Int64:
      return std::to_string(a.as<std::int64_t>()[i]);
    case DType::UInt8:
      return std::to_string(static_cast<unsigned>(a.as<std::uint8_t>()[i]));
    case DType::UInt32:
      return std::to_string(a.as<std::uint32_t>()[i]);
  }
  throw std::logic_error("unknown DType");
}

/// Writes `count` values per line, `per_line` of them on each line, indented.
template <class ValueText>
void write_values(std::ostream& out, std::int64_t count, std::int64_t per_line, ValueText text) {
  for (std::int64_t i = 0; i < count; ++i) {
    out << (i % per_line == 0 ? "          " : " ") << text(i);
    if (i % per_line == per_line - 1 || i == count - 1) out << '\n';
  }
}

void write_field(std::ostream& out, const VtuField& f, std::int64_t expected_rows,
                 const std::string& where) {
  const NpyArray& a = f.values;
  if (a.shape.empty() || a.shape[0] != expected_rows)
    throw InvalidInput(
        "vtu " + where + " field '" + f.name + "' has " +
        (a.shape.empty() ? std::string("no rows (0-d)") : std::to_string(a.shape[0]) + " rows") +
        ", expected " + std::to_string(expected_rows));
  std::int64_t components = 1;
  for (std::size_t d = 1; d < a.shape.size(); ++d) components *= a.shape[d];
  if (components == 0)
    throw InvalidInput("vtu " + where + " field '" + f.name + "' has no components");
  out << "        <DataArray type=\"" << vtk_type(a.dtype) << "\" Name=\"" << xml_escape(f.name)
      << "\" NumberOfComponents=\"" << components << "\" format=\"ascii\">\n";
  write_values(out, a.size(), components == 1 ? 8 : components,
               [&](std::int64_t i) { return element_text(a, i); });
  out << "        </DataArray>\n";
}

void check_mesh(const Eigen::MatrixXd& V, const Eigen::MatrixXi& F) {
  if (V.cols() != 3 && V.cols() != 2)
    throw InvalidInput("vtu: V has " + std::to_string(V.cols()) + " columns, expected 3 (or 2)");
  if (F.rows() > 0 && (F.cols() < 1 || F.cols() > 4))
    throw InvalidInput("vtu: F has " + std::to_string(F.cols()) +
                       " columns, expected 1 (points), 2 (lines), 3 (triangles) or 4 (quads)");
  for (Eigen::Index f = 0; f < F.rows(); ++f)
    for (Eigen::Index k = 0; k < F.cols(); ++k)
      if (F(f, k) < 0 || F(f, k) >= V.rows())
        throw InvalidInput("vtu: face " + std::to_string(f) + " has vertex index " +
                           std::to_string(F(f, k)) + " out of range [0, " +
                           std::to_string(V.rows()) + ")");
}

void write_points_and_cells(std::ostream& out, const Eigen::MatrixXd& V, const Eigen::MatrixXi& F) {
  out << "      <Points>\n"
      << "        <DataArray type=\"Float64\" NumberOfComponents=\"3\" format=\"ascii\">\n";
  write_values(out, V.rows() * 3, 3, [&](std::int64_t i) {
    const Eigen::Index row = i / 3, col = i % 3;
    return float_text(col < V.cols() ? V(row, col) : 0.0);
  });
  out << "        </DataArray>\n      </Points>\n      <Cells>\n";
  const std::int64_t corners = F.cols();
  const int type = corners == 1   ? kVtkVertex
                   : corners == 2 ? kVtkLine
                   : corners == 4 ? kVtkQuad
                                  : kVtkTriangle;
  out << "        <DataArray type=\"Int64\" Name=\"connectivity\" format=\"ascii\">\n";
  write_values(out, F.rows() * corners, corners < 1 ? 1 : corners,
               [&](std::int64_t i) { return std::to_string(F(i / corners, i % corners)); });
  out << "        </DataArray>\n"
      << "        <DataArray type=\"Int64\" Name=\"offsets\" format=\"ascii\">\n";
  write_values(out, F.rows(), 10,
               [&](std::int64_t i) { return std::to_string((i + 1) * corners); });
  out << "        </DataArray>\n"
      << "        <DataArray type=\"UInt8\" Name=\"types\" format=\"ascii\">\n";
  write_values(out, F.rows(), 20, [&](std::int64_t) { return std::to_string(type); });
  out << "        </DataArray>\n      </Cells>\n";
}

}  // namespace

std::string vtu_text(const Eigen::MatrixXd& V, const Eigen::MatrixXi& F,
                     const std::vector<VtuField>& point_fields,
                     const std::vector<VtuField>& cell_fields) {
  check_mesh(V, F);
  std::ostringstream out;
  out << "<?xml version=\"1.0\"?>\n"
      << "<VTKFile type=\"UnstructuredGrid\" version=\"1.0\" byte_order=\"LittleEndian\" "
         "header_type=\"UInt64\">\n"
      << "  <UnstructuredGrid>\n"
      << "    <Piece NumberOfPoints=\"" << V.rows() << "\" NumberOfCells=\"" << F.rows() << "\">\n";
  out << "      <PointData>\n";
  for (const auto& f : point_fields) write_field(out, f, V.rows(), "point");
  out << "      </PointData>\n      <CellData>\n";
  for (const auto& f : cell_fields) write_field(out, f, F.rows(), "cell");
  out << "      </CellData>\n";
  write_points_and_cells(out, V, F);
  out << "    </Piece>\n  </UnstructuredGrid>\n</VTKFile>\n";
  return out.str();
}

void write_vtu(const std::filesystem::path& file, const Eigen::MatrixXd& V,
               const Eigen::MatrixXi& F, const std::vector<VtuField>& point_fields,
               const std::vector<VtuField>& cell_fields) {
  const std::string text = vtu_text(V, F, point_fields, cell_fields);
  std::ofstream file_out(file, std::ios::binary | std::ios::trunc);
  if (!file_out) throw IoError(file.string() + ": cannot open for writing");
  file_out.write(text.data(), static_cast<std::streamsize>(text.size()));
  file_out.close();
  if (!file_out) throw IoError(file.string() + ": write failed");
}

}  // namespace specquad::store
