#pragma once
// NumPy .npy files (format version 1.0/2.0 read, 1.0 written when the header fits): little-endian,
// C order, any shape. The six dtypes the project uses: float64, float32, int32, int64, uint8,
// uint32. Parsing is strict: a truncated file, a header that lies about its size, a Fortran-order
// or big-endian array, or an unknown dtype is an InvalidInput naming the file.

#include <cstdint>
#include <cstring>
#include <filesystem>
#include <span>
#include <string>
#include <type_traits>
#include <vector>

#include <Eigen/Core>

#include "specquad/core/errors.hpp"

namespace specquad::store {

enum class DType { Float64, Float32, Int32, Int64, UInt8, UInt32 };

/// NumPy's name of a dtype ("float64", ...).
std::string dtype_name(DType t);
/// NumPy's descr string ("<f8", "<i4", "|u1", ...).
std::string dtype_descr(DType t);
/// Bytes per element.
std::size_t dtype_size(DType t);

template <class T>
constexpr DType dtype_of();
template <>
constexpr DType dtype_of<double>() {
  return DType::Float64;
}
template <>
constexpr DType dtype_of<float>() {
  return DType::Float32;
}
template <>
constexpr DType dtype_of<std::int32_t>() {
  return DType::Int32;
}
template <>
constexpr DType dtype_of<std::int64_t>() {
  return DType::Int64;
}
template <>
constexpr DType dtype_of<std::uint8_t>() {
  return DType::UInt8;
}
template <>
constexpr DType dtype_of<std::uint32_t>() {
  return DType::UInt32;
}

/// An n-dimensional array in C order: `data` holds product(shape) elements of `dtype`,
/// little-endian. A 0-d array has an empty shape and one element.
struct NpyArray {
  DType dtype = DType::Float64;
  std::vector<std::int64_t> shape;
  std::vector<std::uint8_t> data;

  /// Number of elements (product of shape).
  std::int64_t size() const;
  /// Typed view; throws InvalidInput if T does not match dtype.
  template <class T>
  const T* as() const {
    if (dtype_of<T>() != dtype)
      throw InvalidInput("array has dtype " + dtype_name(dtype) + ", expected " +
                         dtype_name(dtype_of<T>()));
    return reinterpret_cast<const T*>(data.data());
  }
};

/// Writes `a` to `file` (overwriting). Throws IoError if the file cannot be written.
void write_npy(const std::filesystem::path& file, const NpyArray& a);
/// Reads `file`. Throws InvalidInput (with the file name and what is wrong) on any malformation.
NpyArray read_npy(const std::filesystem::path& file);
/// Parses .npy bytes held in memory; `label` names the source in error messages.
NpyArray parse_npy(const std::vector<std::uint8_t>& bytes, const std::string& label);
/// The same, from a view of the bytes (no copy of the file).
NpyArray parse_npy(std::span<const std::uint8_t> bytes, const std::string& label);
/// The same, taking over the bytes' buffer for the array's data (no second buffer: the data is
/// moved down over the header in place).
NpyArray parse_npy(std::vector<std::uint8_t>&& bytes, const std::string& label);
/// Serialises `a` to .npy bytes.
std::vector<std::uint8_t> serialise_npy(const NpyArray& a);
/// The .npy header of `a` (magic, version, length, dict, padding): serialise_npy(a) is this
/// followed by a.data. Throws InvalidInput if a.data does not match shape and dtype.
std::vector<std::uint8_t> npy_header(const NpyArray& a);

/// An array from raw elements in C order.
template <class T>
NpyArray make_npy(const T* values, std::vector<std::int64_t> shape) {
  NpyArray a;
  a.dtype = dtype_of<T>();
  a.shape = std::move(shape);
  a.data.resize(static_cast<std::size_t>(a.size()) * sizeof(T));
  if (!a.data.empty()) std::memcpy(a.data.data(), values, a.data.size());
  return a;
}

/// A 2-d array (rows x cols) from an Eigen matrix, or 1-d (rows,) from a column vector
/// (compile-time 1 column). Elements are converted to T.
template <class T, class Derived>
NpyArray matrix_to_npy(const Eigen::DenseBase<Derived>& m) {
  using RowMajor = Eigen::Matrix<T, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;
  RowMajor rm = m.derived().template cast<T>();
  std::vector<std::int64_t> shape;
  if constexpr (Derived::ColsAtCompileTime == 1)
    shape = {static_cast<std::int64_t>(rm.rows())};
  else
    shape = {static_cast<std::int64_t>(rm.rows()), static_cast<std::int64_t>(rm.cols())};
  return make_npy<T>(rm.data(), shape);
}

/// A std::vector as a 1-d array.
template <class T>
NpyArray vector_to_npy(const std::vector<T>& v) {
  return make_npy<T>(v.data(), {static_cast<std::int64_t>(v.size())});
}

/// A 2-d array (or 1-d as one column) as an Eigen matrix of T; the dtype must be T.
template <class T>
Eigen::Matrix<T, Eigen::Dynamic, Eigen::Dynamic> npy_to_matrix(const NpyArray& a) {
  const T* p = a.as<T>();
  if (a.shape.size() > 2)
    throw InvalidInput("array has " + std::to_string(a.shape.size()) +
                       " dimensions, expected 1 or 2");
  const Eigen::Index rows = a.shape.empty() ? 1 : a.shape[0];
  const Eigen::Index cols = a.shape.size() == 2 ? a.shape[1] : 1;
  using RowMajor = Eigen::Matrix<T, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;
  return Eigen::Map<const RowMajor>(p, rows, cols);
}

/// A 1-d array as an Eigen column vector of T (dtype must be T, shape (n,) or (n,1)).
template <class T>
Eigen::Matrix<T, Eigen::Dynamic, 1> npy_to_vector(const NpyArray& a) {
  const T* p = a.as<T>();
  if (!(a.shape.size() == 1 || (a.shape.size() == 2 && a.shape[1] == 1)))
    throw InvalidInput("array is not a vector");
  return Eigen::Map<const Eigen::Matrix<T, Eigen::Dynamic, 1>>(p, a.shape[0]);
}

}  // namespace specquad::store
