#include <omp.h>
#include <catch2/catch.hpp>

#include "specquad/core/capped_openmp_teams.hpp"

using specquad::CappedOpenMpTeams;

namespace {

/// The size of the team a region asking for `requested` threads gets.
int team_size(int requested) {
  int size = 0;
#pragma omp parallel num_threads(requested)
  {
#pragma omp single
    size = omp_get_num_threads();
  }
  return size;
}

}  // namespace

TEST_CASE("capped OpenMP teams: dynamic inside the scope, the old setting after") {
  omp_set_dynamic(0);
  {
    const CappedOpenMpTeams capped;
    CHECK(omp_get_dynamic() == 1);
    {
      const CappedOpenMpTeams nested;
      CHECK(omp_get_dynamic() == 1);
    }
    CHECK(omp_get_dynamic() == 1);  // the inner scope restores the outer one's setting
  }
  CHECK(omp_get_dynamic() == 0);
}

TEST_CASE("capped OpenMP teams: a num_threads clause above the core count gets at most the cores") {
  omp_set_dynamic(0);
  const int cores = omp_get_num_procs();
  CHECK(team_size(4 * cores) == 4 * cores);  // uncapped, the clause is obeyed: oversubscription
  const CappedOpenMpTeams capped;
  const int capped_size = team_size(4 * cores);
  CHECK(capped_size >= 1);
  CHECK(capped_size <= cores);
}
