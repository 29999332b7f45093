#include "specquad/core/capped_openmp_teams.hpp"

#ifdef _OPENMP
#include <omp.h>
#endif

namespace specquad {

#ifdef _OPENMP
CappedOpenMpTeams::CappedOpenMpTeams() : previous_(omp_get_dynamic()) {
  omp_set_dynamic(1);
}
CappedOpenMpTeams::~CappedOpenMpTeams() {
  omp_set_dynamic(previous_);
}
#else
CappedOpenMpTeams::CappedOpenMpTeams() = default;
CappedOpenMpTeams::~CappedOpenMpTeams() = default;
#endif

}  // namespace specquad
