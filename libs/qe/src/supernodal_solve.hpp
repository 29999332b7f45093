#pragma once
// Triangular solves with a CHOLMOD supernodal LL^T factor on two threads.
//
// One solve with the factor streams it from memory twice (forward, then backward), so it is
// bound by memory bandwidth, and one core of the benchmark machine draws about half of what two
// do. The supernodal elimination tree is split once into two groups of disjoint subtrees of about
// equal size, plus the "top" supernodes above them (the last separators of the nested
// dissection). Forward: each group eliminates its subtrees on its own thread, keeping its updates
// of the top rows in a private buffer; the buffers are added (group 0's, then group 1's) and the
// top is eliminated. Backward: the top first, then the groups in parallel (they read the top's
// values and write only their own). The grouping depends only on the factor's structure, not on
// the number of threads, so the result is the same bytes whether the two groups run on one
// thread or on two.

#include <cstdint>
#include <vector>

#include <cholmod.h>

namespace specquad::qe::detail {

/// The fixed two-way split of a supernodal factor's elimination tree.
struct SupernodalSchedule {
  std::vector<std::int64_t>
      group[2];                   ///< supernodes of each group, in increasing (topological) order
  std::vector<std::int64_t> top;  ///< the remaining supernodes, in increasing order
  std::vector<std::int64_t> top_rows;  ///< the columns of the top supernodes
  std::vector<std::uint8_t> owner;     ///< per column: 0 or 1 (its group), 2 (top)
  std::int64_t max_rows = 0;           ///< largest supernode row count (workspace size)
  double top_share = 0.0;              ///< fraction of the factor's entries in the top
  double balance = 0.0;                ///< smaller group's entries / larger group's
};

/// Splits the elimination tree of `L` (supernodal, LL^T) as described above. n log n.
SupernodalSchedule split_supernodal_tree(const cholmod_factor& L);

/// Solves L L^T y = x in place, x in the factor's (permuted) order: x holds L->n values.
/// `parallel` runs the two groups on two threads (false: one after the other, same result).
void supernodal_solve(const cholmod_factor& L, const SupernodalSchedule& schedule, double* x,
                      bool parallel);

}  // namespace specquad::qe::detail
