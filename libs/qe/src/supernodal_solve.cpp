#include "supernodal_solve.hpp"

#include <algorithm>
#include <thread>

extern "C" {
void dgemv_(const char* trans, const int* m, const int* n, const double* alpha, const double* a,
            const int* lda, const double* x, const int* incx, const double* beta, double* y,
            const int* incy);
void dtrsv_(const char* uplo, const char* trans, const char* diag, const int* n, const double* a,
            const int* lda, double* x, const int* incx);
}

namespace specquad::qe::detail {
namespace {

/// The arrays of one supernode s: columns [k1, k2), rows (row indices) rows[0..nsrow), values a
/// column-major nsrow x nscol block whose first nscol rows are the diagonal block.
struct Supernode {
  std::int64_t k1, nscol, nsrow;
  const std::int64_t* rows;
  const double* a;
};

Supernode supernode(const cholmod_factor& L, std::int64_t s) {
  const auto* super = static_cast<const std::int64_t*>(L.super);
  const auto* pi = static_cast<const std::int64_t*>(L.pi);
  const auto* px = static_cast<const std::int64_t*>(L.px);
  return {super[s], super[s + 1] - super[s], pi[s + 1] - pi[s],
          static_cast<const std::int64_t*>(L.s) + pi[s], static_cast<const double*>(L.x) + px[s]};
}

/// Supernode s's parent in the supernodal elimination tree (-1 at a root).
std::vector<std::int64_t> supernode_parents(const cholmod_factor& L) {
  const auto nsuper = static_cast<std::int64_t>(L.nsuper);
  std::vector<std::int64_t> column_owner(L.n);
  for (std::int64_t s = 0; s < nsuper; ++s) {
    const Supernode sn = supernode(L, s);
    std::fill_n(column_owner.begin() + sn.k1, sn.nscol, s);
  }
  std::vector<std::int64_t> parent(static_cast<std::size_t>(nsuper), -1);
  for (std::int64_t s = 0; s < nsuper; ++s) {
    const Supernode sn = supernode(L, s);
    if (sn.nsrow > sn.nscol) parent[s] = column_owner[sn.rows[sn.nscol]];
  }
  return parent;
}

// The dense kernels on one supernode's block. The products are BLAS dgemv; the triangular
// solves with the diagonal block are BLAS dtrsv on the (single-threaded) top but a plain loop
// in the two groups: OpenBLAS's dtrsv takes a lock for its work buffer, and two threads calling
// it for thousands of small blocks spent their time waiting on each other (beetle: 0.031 s a
// solve against 0.025 s with the loop).

/// e -= A x (e and x of length m and k), or e -= A^T x if `transposed` (lengths k and m), for a
/// column-major m x k block A with leading dimension lda.
void subtract_product(const double* a, std::int64_t lda, std::int64_t m, std::int64_t k,
                      bool transposed, const double* x, double* e) {
  if (m == 0 || k == 0) return;
  const int rows = static_cast<int>(m), cols = static_cast<int>(k), ld = static_cast<int>(lda);
  const int one = 1;
  const double minus_one = -1.0, plus_one = 1.0;
  dgemv_(transposed ? "T" : "N", &rows, &cols, &minus_one, a, &ld, x, &one, &plus_one, e, &one);
}

/// sum_i a[i] y[i] for i < m, in four interleaved partial sums (a fixed order).
double dot(const double* __restrict a, const double* __restrict y, std::int64_t m) {
  double s0 = 0.0, s1 = 0.0, s2 = 0.0, s3 = 0.0;
  std::int64_t i = 0;
  for (; i + 4 <= m; i += 4) {
    s0 += a[i] * y[i];
    s1 += a[i + 1] * y[i + 1];
    s2 += a[i + 2] * y[i + 2];
    s3 += a[i + 3] * y[i + 3];
  }
  for (; i < m; ++i) s0 += a[i] * y[i];
  return (s0 + s1) + (s2 + s3);
}

/// y[0..m) -= a[0..m) * t.
void subtract_multiple(const double* __restrict a, double t, std::int64_t m, double* __restrict y) {
  for (std::int64_t i = 0; i < m; ++i) y[i] -= a[i] * t;
}

/// e := D^-1 e (or D^-T e if `transposed`) for the k x k lower triangle D at a (leading
/// dimension lda); BLAS if `blas`, else a loop.
void triangular_solve(const double* a, std::int64_t lda, std::int64_t k, double* e, bool transposed,
                      bool blas) {
  if (blas) {
    const int n = static_cast<int>(k), ld = static_cast<int>(lda), one = 1;
    dtrsv_("L", transposed ? "T" : "N", "N", &n, a, &ld, e, &one);
    return;
  }
  if (!transposed) {
    for (std::int64_t j = 0; j < k; ++j) {
      const double* col = a + j * lda;
      e[j] /= col[j];
      subtract_multiple(col + j + 1, e[j], k - j - 1, e + j + 1);
    }
    return;
  }
  for (std::int64_t j = k - 1; j >= 0; --j) {
    const double* col = a + j * lda;
    e[j] = (e[j] - dot(col + j + 1, e + j + 1, k - j - 1)) / col[j];
  }
}

/// x[rows] gathered into e, from the group's own values or, on top rows, its update buffer.
void gather(const Supernode& sn, const double* x, const double* top_buffer,
            const std::uint8_t* owner, std::uint8_t group, double* e) {
  for (std::int64_t i = 0; i < sn.nsrow; ++i) {
    const std::int64_t r = sn.rows[i];
    e[i] = (top_buffer && owner[r] != group) ? top_buffer[r] : x[r];
  }
}

void scatter(const Supernode& sn, const double* e, std::int64_t count, double* x,
             double* top_buffer, const std::uint8_t* owner, std::uint8_t group) {
  for (std::int64_t i = 0; i < count; ++i) {
    const std::int64_t r = sn.rows[i];
    ((top_buffer && owner[r] != group) ? top_buffer : x)[r] = e[i];
  }
}

/// Forward elimination of the supernodes `list` (increasing order): x := L^-1 x on their
/// columns, their updates of other rows into x, or into top_buffer for rows outside `group`.
/// top_buffer null: the top (every row in x, BLAS triangular solves).
void forward(const cholmod_factor& L, const std::vector<std::int64_t>& list, double* x,
             double* top_buffer, const std::uint8_t* owner, std::uint8_t group,
             std::vector<double>& e) {
  for (std::int64_t s : list) {
    const Supernode sn = supernode(L, s);
    gather(sn, x, top_buffer, owner, group, e.data());
    triangular_solve(sn.a, sn.nsrow, sn.nscol, e.data(), false, top_buffer == nullptr);
    subtract_product(sn.a + sn.nscol, sn.nsrow, sn.nsrow - sn.nscol, sn.nscol, false, e.data(),
                     e.data() + sn.nscol);
    scatter(sn, e.data(), sn.nsrow, x, top_buffer, owner, group);
  }
}

/// Backward substitution over `list` (taken in decreasing order): x := L^-T x on their columns,
/// reading the (already solved) values of the rows below them; `blas` as triangular_solve.
void backward(const cholmod_factor& L, const std::vector<std::int64_t>& list, double* x, bool blas,
              std::vector<double>& e) {
  for (auto it = list.rbegin(); it != list.rend(); ++it) {
    const Supernode sn = supernode(L, *it);
    gather(sn, x, nullptr, nullptr, 0, e.data());
    subtract_product(sn.a + sn.nscol, sn.nsrow, sn.nsrow - sn.nscol, sn.nscol, true,
                     e.data() + sn.nscol, e.data());
    triangular_solve(sn.a, sn.nsrow, sn.nscol, e.data(), true, blas);
    scatter(sn, e.data(), sn.nscol, x, nullptr, nullptr, 0);
  }
}

/// Runs task(0) and task(1), on two threads if `parallel`.
template <class Task>
void run_both(bool parallel, const Task& task) {
  if (!parallel) {
    task(0);
    task(1);
    return;
  }
  std::thread second([&] { task(1); });
  task(0);
  second.join();
}

}  // namespace

SupernodalSchedule split_supernodal_tree(const cholmod_factor& L) {
  SupernodalSchedule out;
  const auto nsuper = static_cast<std::int64_t>(L.nsuper);
  const std::vector<std::int64_t> parent = supernode_parents(L);
  std::vector<std::vector<std::int64_t>> children(static_cast<std::size_t>(nsuper));
  std::vector<double> weight(static_cast<std::size_t>(nsuper), 0.0);  // of the whole subtree
  for (std::int64_t s = 0; s < nsuper; ++s) {                         // children precede parents
    const Supernode sn = supernode(L, s);
    out.max_rows = std::max(out.max_rows, sn.nsrow);
    weight[s] += static_cast<double>(sn.nsrow) * static_cast<double>(sn.nscol);
    if (parent[s] >= 0) {
      weight[parent[s]] += weight[s];
      children[parent[s]].push_back(s);
    }
  }
  double total = 0.0;
  std::vector<std::int64_t> candidates;
  for (std::int64_t s = 0; s < nsuper; ++s)
    if (parent[s] < 0) {
      candidates.push_back(s);
      total += weight[s];
    }
  // Open the heaviest subtree (its root goes to the top) while one is heavier than an eighth of
  // the factor and the top is still small.
  double top_weight = 0.0;
  const auto heavier = [&](std::int64_t a, std::int64_t b) {
    return weight[a] != weight[b] ? weight[a] > weight[b] : a < b;
  };
  while (!candidates.empty()) {
    const auto it = std::min_element(candidates.begin(), candidates.end(), heavier);
    const std::int64_t s = *it;
    if (weight[s] <= total / 8 || top_weight > 0.3 * total) break;
    candidates.erase(it);
    const Supernode sn = supernode(L, s);
    top_weight += static_cast<double>(sn.nsrow) * static_cast<double>(sn.nscol);
    candidates.insert(candidates.end(), children[s].begin(), children[s].end());
  }
  // Longest-processing-time assignment of the subtrees to the two groups.
  std::sort(candidates.begin(), candidates.end(), heavier);
  out.owner.assign(L.n, 2);
  std::vector<std::uint8_t> group_of(static_cast<std::size_t>(nsuper), 2);
  double load[2] = {0.0, 0.0};
  for (std::int64_t root : candidates) {
    const std::uint8_t g = load[1] < load[0] ? 1 : 0;
    load[g] += weight[root];
    group_of[root] = g;
  }
  // Descendants inherit their subtree root's group (parents come after children, so walk down).
  for (std::int64_t s = nsuper - 1; s >= 0; --s)
    if (group_of[s] == 2 && parent[s] >= 0 && group_of[parent[s]] != 2)
      group_of[s] = group_of[parent[s]];
  for (std::int64_t s = 0; s < nsuper; ++s) {
    const Supernode sn = supernode(L, s);
    if (group_of[s] == 2) {
      out.top.push_back(s);
      for (std::int64_t k = sn.k1; k < sn.k1 + sn.nscol; ++k) out.top_rows.push_back(k);
    } else {
      out.group[group_of[s]].push_back(s);
      std::fill_n(out.owner.begin() + sn.k1, sn.nscol, group_of[s]);
    }
  }
  out.top_share = total > 0 ? top_weight / total : 0.0;
  out.balance = std::max(load[0], load[1]) > 0
                    ? std::min(load[0], load[1]) / std::max(load[0], load[1])
                    : 1.0;
  return out;
}

void supernodal_solve(const cholmod_factor& L, const SupernodalSchedule& schedule, double* x,
                      bool parallel) {
  const auto n = static_cast<std::size_t>(L.n);
  const auto e_size = static_cast<std::size_t>(schedule.max_rows);
  std::vector<double> e[2] = {std::vector<double>(e_size), std::vector<double>(e_size)};
  std::vector<double> buffer[2] = {std::vector<double>(n, 0.0), std::vector<double>(n, 0.0)};
  const std::uint8_t* owner = schedule.owner.data();
  run_both(parallel, [&](int g) {
    forward(L, schedule.group[g], x, buffer[g].data(), owner, static_cast<std::uint8_t>(g), e[g]);
  });
  for (std::int64_t r : schedule.top_rows) x[r] += buffer[0][r] + buffer[1][r];
  forward(L, schedule.top, x, nullptr, owner, 2, e[0]);
  backward(L, schedule.top, x, true, e[0]);
  run_both(parallel, [&](int g) { backward(L, schedule.group[g], x, false, e[g]); });
}

}  // namespace specquad::qe::detail
