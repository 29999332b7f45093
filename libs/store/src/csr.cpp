#include "specquad/store/csr.hpp"

#include <algorithm>
#include <limits>
#include <numeric>

namespace specquad::store {
namespace {

/// Element `i` of an integer array (int32 or int64) as int64.
std::int64_t int_at(const NpyArray& a, std::int64_t i) {
  if (a.dtype == DType::Int64) return a.as<std::int64_t>()[i];
  return a.as<std::int32_t>()[i];
}

void check_vector(const NpyArray& a, const std::string& label, const std::string& part,
                  bool integer) {
  if (a.shape.size() != 1) throw InvalidInput(label + ": " + part + " is not a 1-d array");
  if (integer && a.dtype != DType::Int32 && a.dtype != DType::Int64)
    throw InvalidInput(label + ": " + part + " has dtype " + dtype_name(a.dtype) +
                       ", expected int32 or int64");
  if (!integer && a.dtype != DType::Float64)
    throw InvalidInput(label + ": " + part + " has dtype " + dtype_name(a.dtype) +
                       ", expected float64");
}

}  // namespace

std::array<NpyArray, 3> csr_arrays(const SparseMatrix& m) {
  if (!m.isCompressed()) {
    SparseMatrix c = m;
    c.makeCompressed();
    return csr_arrays(c);
  }
  if (m.cols() > std::numeric_limits<std::int32_t>::max())
    throw InvalidInput("sparse matrix has " + std::to_string(m.cols()) +
                       " columns, more than int32 indices can address");
  const std::int64_t rows = m.rows();
  const std::int64_t nnz = m.nonZeros();
  // The three arrays are filled in place (no intermediate copies: build-operators writes seven
  // matrices of up to 1.5M entries at 120k vertices).
  std::array<NpyArray, 3> out;
  out[0].dtype = DType::Int64;
  out[0].shape = {rows + 1};
  out[0].data.resize(static_cast<std::size_t>(rows + 1) * sizeof(std::int64_t));
  out[1].dtype = DType::Int32;
  out[1].shape = {nnz};
  out[1].data.resize(static_cast<std::size_t>(nnz) * sizeof(std::int32_t));
  out[2].dtype = DType::Float64;
  out[2].shape = {nnz};
  out[2].data.resize(static_cast<std::size_t>(nnz) * sizeof(double));
  auto* indptr = reinterpret_cast<std::int64_t*>(out[0].data.data());
  auto* indices = reinterpret_cast<std::int32_t*>(out[1].data.data());
  auto* data = reinterpret_cast<double*>(out[2].data.data());
  std::copy(m.outerIndexPtr(), m.outerIndexPtr() + rows + 1, indptr);
  std::vector<std::int64_t> order;
  for (std::int64_t r = 0; r < rows; ++r) {
    // Eigen keeps inner indices sorted, but sort anyway: SciPy's has_sorted_indices contract.
    const std::int64_t begin = indptr[r], end = indptr[r + 1];
    order.resize(static_cast<std::size_t>(end - begin));
    std::iota(order.begin(), order.end(), begin);
    std::sort(order.begin(), order.end(), [&](std::int64_t a, std::int64_t b) {
      return m.innerIndexPtr()[a] < m.innerIndexPtr()[b];
    });
    for (std::int64_t k = begin; k < end; ++k) {
      indices[k] = static_cast<std::int32_t>(m.innerIndexPtr()[order[k - begin]]);
      data[k] = m.valuePtr()[order[k - begin]];
    }
  }
  return out;
}

SparseMatrix csr_from_arrays(const NpyArray& indptr, const NpyArray& indices, const NpyArray& data,
                             std::int64_t rows, std::int64_t cols, const std::string& label) {
  if (rows < 0 || cols < 0)
    throw InvalidInput(label + ": negative matrix shape " + std::to_string(rows) + " x " +
                       std::to_string(cols));
  check_vector(indptr, label, "indptr", true);
  check_vector(indices, label, "indices", true);
  check_vector(data, label, "data", false);
  if (indptr.shape[0] != rows + 1)
    throw InvalidInput(label + ": indptr has " + std::to_string(indptr.shape[0]) +
                       " entries, expected rows + 1 = " + std::to_string(rows + 1));
  const std::int64_t nnz = indices.shape[0];
  if (data.shape[0] != nnz)
    throw InvalidInput(label + ": indices has " + std::to_string(nnz) + " entries but data has " +
                       std::to_string(data.shape[0]));
  if (int_at(indptr, 0) != 0) throw InvalidInput(label + ": indptr[0] is not 0");
  if (int_at(indptr, rows) != nnz)
    throw InvalidInput(label + ": indptr[" + std::to_string(rows) +
                       "] = " + std::to_string(int_at(indptr, rows)) + " but there are " +
                       std::to_string(nnz) + " entries");
  // Validate, and see whether every row's columns strictly increase (what csr_arrays writes):
  // then the arrays are Eigen's compressed row-major storage as they are.
  bool canonical = true;
  for (std::int64_t r = 0; r < rows; ++r) {
    const std::int64_t begin = int_at(indptr, r), end = int_at(indptr, r + 1);
    if (end < begin || end > nnz)
      throw InvalidInput(label + ": indptr is not monotone at row " + std::to_string(r) + " (" +
                         std::to_string(begin) + " then " + std::to_string(end) + ")");
    for (std::int64_t k = begin; k < end; ++k) {
      const std::int64_t c = int_at(indices, k);
      if (c < 0 || c >= cols)
        throw InvalidInput(label + ": column index " + std::to_string(c) + " at entry " +
                           std::to_string(k) + " (row " + std::to_string(r) +
                           ") is out of range [0, " + std::to_string(cols) + ")");
      canonical = canonical && (k == begin || c > int_at(indices, k - 1));
    }
  }
  const double* values = data.as<double>();
  SparseMatrix m(rows, cols);
  if (canonical) {
    m.resizeNonZeros(nnz);
    for (std::int64_t r = 0; r <= rows; ++r) m.outerIndexPtr()[r] = int_at(indptr, r);
    for (std::int64_t k = 0; k < nnz; ++k) {
      m.innerIndexPtr()[k] = int_at(indices, k);
      m.valuePtr()[k] = values[k];
    }
    return m;
  }
  std::vector<Eigen::Triplet<double, std::int64_t>> triplets;  // unsorted or repeated columns
  triplets.reserve(static_cast<std::size_t>(nnz));
  for (std::int64_t r = 0; r < rows; ++r)
    for (std::int64_t k = int_at(indptr, r); k < int_at(indptr, r + 1); ++k)
      triplets.emplace_back(r, int_at(indices, k), values[k]);
  m.setFromTriplets(triplets.begin(), triplets.end());  // duplicates are summed, as in SciPy
  m.makeCompressed();
  return m;
}

std::array<std::string, 3> csr_file_names(const std::string& name) {
  return {name + ".indptr.npy", name + ".indices.npy", name + ".data.npy"};
}

}  // namespace specquad::store
