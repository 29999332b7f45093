#pragma once
// Sparse matrices on disk as SciPy-compatible CSR: NAME.indptr.npy (int64, rows+1),
// NAME.indices.npy (int32, nnz, sorted within each row), NAME.data.npy (float64, nnz).
// The shape is not in the files; the manifest records it (state.hpp).

#include <array>
#include <filesystem>
#include <string>

#include <Eigen/SparseCore>

#include "specquad/store/npy.hpp"

namespace specquad::store {

using SparseMatrix = Eigen::SparseMatrix<double, Eigen::RowMajor, std::int64_t>;

/// The three arrays of `m` in CSR form: {indptr, indices, data}. `m` need not be compressed.
std::array<NpyArray, 3> csr_arrays(const SparseMatrix& m);
/// Rebuilds a matrix of `rows` x `cols` from CSR arrays; throws InvalidInput (naming `label`)
/// if indptr is not monotone, sizes disagree, or an index is out of range.
SparseMatrix csr_from_arrays(const NpyArray& indptr, const NpyArray& indices, const NpyArray& data,
                             std::int64_t rows, std::int64_t cols, const std::string& label);

/// File names of a CSR matrix called `name`: {name.indptr.npy, name.indices.npy, name.data.npy}.
std::array<std::string, 3> csr_file_names(const std::string& name);

}  // namespace specquad::store
