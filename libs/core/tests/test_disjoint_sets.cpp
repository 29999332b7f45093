#include <catch2/catch.hpp>

#include "specquad/core/disjoint_sets.hpp"

TEST_CASE("DisjointSets: each set's root is its smallest element, whatever the union order") {
  specquad::DisjointSets a(6), b(6);
  a.unite(4, 2), a.unite(2, 5), a.unite(1, 3);
  b.unite(5, 2), b.unite(3, 1), b.unite(5, 4);
  for (int x = 0; x < 6; ++x) CHECK(a.find(x) == b.find(x));
  CHECK(a.find(0) == 0);
  CHECK(a.find(1) == 1);
  CHECK(a.find(3) == 1);
  CHECK(a.find(4) == 2);
  CHECK(a.find(5) == 2);
  a.unite(5, 3);  // {1, 2, 3, 4, 5}
  for (int x = 1; x < 6; ++x) CHECK(a.find(x) == 1);
}
