// The two-thread supernodal triangular solve against CHOLMOD's own, on a factor large enough
// for a real tree split.

#include <catch2/catch.hpp>

#include <cholmod.h>

#include <algorithm>
#include <vector>

#include "model_problems.hpp"
#include "specquad/qe/cholmod_factor.hpp"
#include "supernodal_solve.hpp"

using namespace specquad::qe;
using namespace specquad::qe::test;

namespace {

/// A CHOLMOD supernodal LL^T factor of K = W^T W + M for the random grid problem (n = N^2).
struct GridFactor {
  cholmod_common common{};
  cholmod_factor* factor = nullptr;
  CscMatrix K;

  explicit GridFactor(int N) {
    const QeProblem p = random_problem(N, 0, -1.0, 11);
    const SparseMatrix W = p.W;
    K = CscMatrix(SparseMatrix(SparseMatrix(W.transpose()) * W) +
                  SparseMatrix(p.mass.asDiagonal()) * 1e3);
    K.makeCompressed();
    cholmod_l_start(&common);
    common.supernodal = CHOLMOD_SUPERNODAL;
    common.final_ll = 1;
    cholmod_sparse* a = lower_triangle();
    factor = cholmod_l_analyze(a, &common);
    cholmod_l_factorize(a, factor, &common);
    cholmod_l_free_sparse(&a, &common);
    REQUIRE(common.status == CHOLMOD_OK);
    REQUIRE(factor->is_super);
  }
  ~GridFactor() {
    cholmod_l_free_factor(&factor, &common);
    cholmod_l_finish(&common);
  }
  /// K's lower triangle as a CHOLMOD matrix (stype -1), built from triplets.
  cholmod_sparse* lower_triangle() {
    const auto n = static_cast<std::size_t>(K.rows());
    cholmod_triplet* t = cholmod_l_allocate_triplet(n, n, static_cast<std::size_t>(K.nonZeros()),
                                                    -1, CHOLMOD_REAL, &common);
    auto* ti = static_cast<std::int64_t*>(t->i);
    auto* tj = static_cast<std::int64_t*>(t->j);
    auto* tx = static_cast<double*>(t->x);
    for (Eigen::Index j = 0; j < K.outerSize(); ++j)
      for (CscMatrix::InnerIterator it(K, j); it; ++it)
        if (it.row() >= j) {
          ti[t->nnz] = it.row();
          tj[t->nnz] = j;
          tx[t->nnz] = it.value();
          ++t->nnz;
        }
    cholmod_sparse* a = cholmod_l_triplet_to_sparse(t, t->nnz, &common);
    cholmod_l_free_triplet(&t, &common);
    return a;
  }
};

Eigen::VectorXd wave(Eigen::Index n) {
  return Eigen::VectorXd::LinSpaced(n, 0.0, 40.0).array().sin() + 0.5;
}

}  // namespace

TEST_CASE("split_supernodal_tree: two closed groups of subtrees and a small top",
          "[qe][supernodal]") {
  GridFactor g(120);
  const detail::SupernodalSchedule s = detail::split_supernodal_tree(*g.factor);
  const auto nsuper = static_cast<std::int64_t>(g.factor->nsuper);
  std::vector<int> where(static_cast<std::size_t>(nsuper), -1);
  for (int k = 0; k < 2; ++k)
    for (std::int64_t sn : s.group[k]) where[sn] = k;
  for (std::int64_t sn : s.top) where[sn] = 2;
  CHECK(std::count(where.begin(), where.end(), -1) == 0);
  CHECK(s.group[0].size() + s.group[1].size() + s.top.size() == static_cast<std::size_t>(nsuper));
  CHECK(!s.group[0].empty());
  CHECK(!s.group[1].empty());
  CHECK(s.top_share < 0.35);
  CHECK(s.balance > 0.7);
  // Every supernode's parent is in its own group or in the top, and the top is closed upwards.
  const auto* super = static_cast<const std::int64_t*>(g.factor->super);
  const auto* pi = static_cast<const std::int64_t*>(g.factor->pi);
  const auto* rows = static_cast<const std::int64_t*>(g.factor->s);
  std::vector<std::int64_t> column_owner(g.factor->n);
  for (std::int64_t sn = 0; sn < nsuper; ++sn)
    std::fill(column_owner.begin() + super[sn], column_owner.begin() + super[sn + 1], sn);
  for (std::int64_t sn = 0; sn < nsuper; ++sn) {
    const std::int64_t nscol = super[sn + 1] - super[sn];
    if (pi[sn + 1] - pi[sn] == nscol) continue;  // a root
    const int up = where[column_owner[rows[pi[sn] + nscol]]];
    CHECK((up == where[sn] || up == 2));
  }
  for (std::int64_t r : s.top_rows) CHECK(s.owner[r] == 2);
}

TEST_CASE("supernodal_solve: CHOLMOD's answer, the same bytes on one thread or two",
          "[qe][supernodal]") {
  GridFactor g(120);
  const detail::SupernodalSchedule s = detail::split_supernodal_tree(*g.factor);
  const Eigen::Index n = g.K.rows();
  const Eigen::VectorXd b = wave(n);
  // CHOLMOD's own L L^T solve in the permuted order (CHOLMOD_LDLt on an LL^T factor: L L^T).
  const auto* perm = static_cast<const std::int64_t*>(g.factor->Perm);
  Eigen::VectorXd pb(n);
  for (Eigen::Index k = 0; k < n; ++k) pb(k) = b(perm[k]);
  cholmod_dense rhs{};
  rhs.nrow = rhs.d = rhs.nzmax = static_cast<std::size_t>(n);
  rhs.ncol = 1;
  rhs.x = pb.data();
  rhs.xtype = CHOLMOD_REAL;
  rhs.dtype = CHOLMOD_DOUBLE;
  cholmod_dense* ref = cholmod_l_solve(CHOLMOD_LDLt, g.factor, &rhs, &g.common);
  REQUIRE(ref);
  const Eigen::Map<const Eigen::VectorXd> expected(static_cast<const double*>(ref->x), n);

  Eigen::VectorXd serial = pb, parallel = pb;
  detail::supernodal_solve(*g.factor, s, serial.data(), false);
  detail::supernodal_solve(*g.factor, s, parallel.data(), true);
  CHECK((serial - expected).norm() <= 1e-12 * expected.norm());
  CHECK(std::equal(serial.data(), serial.data() + n, parallel.data()));
  cholmod_l_free_dense(&ref, &g.common);
}

TEST_CASE("CholmodFactor::solve on a large factor solves K x = b", "[qe][supernodal]") {
  GridFactor g(150);
  CholmodFactor chol;
  chol.factorize(g.K, "K");
  REQUIRE(chol.factor_nnz() >= 2'000'000);  // the two-thread path
  const Eigen::VectorXd b = wave(g.K.rows());
  const Eigen::VectorXd x = chol.solve(b);
  CHECK((g.K * x - b).norm() <= 1e-10 * b.norm());
  CHECK((x - chol.solve_columns(b)).norm() <= 1e-12 * x.norm());
  CHECK(chol.solve(b) == x);  // deterministic
}
