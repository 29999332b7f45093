#pragma once
// A scope in which OpenMP teams are capped at the free cores, whatever size they ask for.
//
// CHOLMOD 3 (SuiteSparse 5.12, Debian's build) runs parts of its supernodal factorisation in
// OpenMP regions of a team size compiled into the library (CHOLMOD_OMP_NUM_THREADS = 4), one
// region per supernode. On a 2-core machine those teams oversubscribe the cores: each region's
// barrier then waits for threads that are not running, and on the benchmark virtual machine the
// wake-ups (futex system calls) took most of a factorisation's time. With OpenMP's dynamic
// adjustment on, the runtime gives a team no more threads than there are cores not counted in
// the load average, and a num_threads clause no longer overrides that (docs/DESIGN.md, "CHOLMOD's
// thread teams"). Results do not depend on the team size: CHOLMOD's regions split copies and
// assembly, not sums.

namespace specquad {

/// While alive, the OpenMP parallel regions this thread starts (CHOLMOD's included) use dynamic
/// team sizes (omp_set_dynamic(1)); the previous setting is restored on destruction. A no-op in
/// a build without OpenMP.
class CappedOpenMpTeams {
 public:
  CappedOpenMpTeams();
  ~CappedOpenMpTeams();
  CappedOpenMpTeams(const CappedOpenMpTeams&) = delete;
  CappedOpenMpTeams& operator=(const CappedOpenMpTeams&) = delete;

 private:
  int previous_ = 0;
};

}  // namespace specquad
