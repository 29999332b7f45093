// CSR triples: SciPy's layout on a known matrix, round trips, and validation of bad triples.

#include <catch2/catch.hpp>

#include "specquad/store/csr.hpp"

using namespace specquad;
using namespace specquad::store;

namespace {

SparseMatrix from_dense(const Eigen::MatrixXd& d) {
  return d.sparseView().pruned();
}

template <class T>
std::vector<T> values_of(const NpyArray& a) {
  return std::vector<T>(a.as<T>(), a.as<T>() + a.size());
}

}  // namespace

TEST_CASE("csr_arrays gives SciPy's indptr/indices/data", "[csr]") {
  Eigen::MatrixXd d(3, 3);
  d << 1, 0, 2,  //
      0, 0, 0,   //
      0, 3, 0;
  const auto parts = csr_arrays(from_dense(d));
  CHECK(parts[0].dtype == DType::Int64);
  CHECK(parts[1].dtype == DType::Int32);
  CHECK(parts[2].dtype == DType::Float64);
  CHECK(values_of<std::int64_t>(parts[0]) == std::vector<std::int64_t>{0, 2, 2, 3});
  CHECK(values_of<std::int32_t>(parts[1]) == std::vector<std::int32_t>{0, 2, 1});
  CHECK(values_of<double>(parts[2]) == std::vector<double>{1, 2, 3});
  CHECK(csr_file_names("L")[0] == "L.indptr.npy");
  CHECK(csr_file_names("L")[1] == "L.indices.npy");
  CHECK(csr_file_names("L")[2] == "L.data.npy");
}

TEST_CASE("csr round trip, including uncompressed and empty matrices", "[csr]") {
  SparseMatrix m(5, 7);
  m.insert(4, 6) = -1.5;  // inserted out of order, left uncompressed
  m.insert(0, 3) = 2.0;
  m.insert(0, 1) = 0.25;
  m.insert(2, 0) = 7.0;
  REQUIRE(!m.isCompressed());
  const auto parts = csr_arrays(m);
  const SparseMatrix back = csr_from_arrays(parts[0], parts[1], parts[2], 5, 7, "m");
  CHECK(back.nonZeros() == 4);
  CHECK(Eigen::MatrixXd(back) == Eigen::MatrixXd(m));

  const SparseMatrix empty(3, 4);
  const auto e = csr_arrays(empty);
  CHECK(values_of<std::int64_t>(e[0]) == std::vector<std::int64_t>{0, 0, 0, 0});
  CHECK(e[1].size() == 0);
  const SparseMatrix e_back = csr_from_arrays(e[0], e[1], e[2], 3, 4, "e");
  CHECK(e_back.rows() == 3);
  CHECK(e_back.cols() == 4);
  CHECK(e_back.nonZeros() == 0);
}

TEST_CASE("csr_from_arrays accepts SciPy's int32 indptr", "[csr]") {
  const auto indptr = vector_to_npy(std::vector<std::int32_t>{0, 1, 2});
  const auto indices = vector_to_npy(std::vector<std::int32_t>{1, 0});
  const auto data = vector_to_npy(std::vector<double>{5, 6});
  const SparseMatrix m = csr_from_arrays(indptr, indices, data, 2, 2, "s");
  CHECK(m.coeff(0, 1) == 5);
  CHECK(m.coeff(1, 0) == 6);
}

TEST_CASE("csr_from_arrays sorts unsorted columns and sums repeated ones, as SciPy", "[csr]") {
  // Row 0: columns 2, 0, 2 (unsorted, 2 repeated); row 1: column 1.
  const auto indptr = vector_to_npy(std::vector<std::int64_t>{0, 3, 4});
  const auto indices = vector_to_npy(std::vector<std::int32_t>{2, 0, 2, 1});
  const auto data = vector_to_npy(std::vector<double>{1, 2, 3, 4});
  const SparseMatrix m = csr_from_arrays(indptr, indices, data, 2, 3, "u");
  CHECK(m.nonZeros() == 3);
  CHECK(m.coeff(0, 0) == 2);
  CHECK(m.coeff(0, 2) == 4);
  CHECK(m.coeff(1, 1) == 4);
  CHECK(m.isCompressed());
}

TEST_CASE("csr_from_arrays rejects inconsistent triples naming the matrix", "[csr]") {
  const auto data2 = vector_to_npy(std::vector<double>{1, 2});
  const auto idx2 = vector_to_npy(std::vector<std::int32_t>{0, 1});
  auto message = [&](const NpyArray& indptr, const NpyArray& indices, const NpyArray& data,
                     std::int64_t rows, std::int64_t cols) -> std::string {
    try {
      csr_from_arrays(indptr, indices, data, rows, cols, "ops/L");
    } catch (const InvalidInput& e) {
      return e.what();
    }
    return "no error";
  };
  auto ip = [](std::vector<std::int64_t> v) { return vector_to_npy(v); };
  CHECK_THAT(message(ip({0, 2, 1, 2}), idx2, data2, 3, 2), Catch::Contains("not monotone"));
  CHECK_THAT(message(ip({0, 3, 2}), idx2, data2, 2, 2), Catch::Contains("not monotone"));
  CHECK_THAT(message(ip({0, 1, 2}), idx2, data2, 2, 1), Catch::Contains("out of range"));
  CHECK_THAT(message(ip({0, 1, 2}), idx2, data2, 3, 2), Catch::Contains("rows + 1"));
  CHECK_THAT(message(ip({1, 1, 2}), idx2, data2, 2, 2), Catch::Contains("indptr[0]"));
  CHECK_THAT(message(ip({0, 1, 1}), idx2, data2, 2, 2), Catch::Contains("entries"));
  CHECK_THAT(message(ip({0, 1, 2}), idx2, vector_to_npy(std::vector<double>{1}), 2, 2),
             Catch::Contains("data has 1"));
  CHECK_THAT(message(ip({0, 1, 2}), vector_to_npy(std::vector<float>{0, 1}), data2, 2, 2),
             Catch::Contains("expected int32 or int64"));
  CHECK_THAT(message(ip({0, 1, 2}), idx2, data2, 2, 2), Catch::Contains("no error"));
  CHECK_THAT(message(ip({0, 2, 1, 2}), idx2, data2, 3, 2), Catch::StartsWith("ops/L: "));
}
