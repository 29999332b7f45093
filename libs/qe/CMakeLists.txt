# The quasi-eigenfunction solvers (paper eqs. 12-14) and the eigen mode for closed surfaces.
# CHOLMOD's supernodal kernels call the BLAS that Debian's libcholmod links (libblas.so.3, which
# the alternatives system points at OpenBLAS or the reference BLAS); supernodal_solve.cpp calls the
# same BLAS (dtrsv, dgemv) directly.
find_package(BLAS REQUIRED)
find_package(Threads REQUIRED)
add_library(specquad_qe
  src/quasi_eigenfunction.cpp
  src/cholmod_factor.cpp
  src/supernodal_solve.cpp
  src/kkt_umfpack.cpp
  src/augmented_cholmod.cpp
  src/constraint_space.cpp
  src/eigen_mode.cpp
  src/surface_components.cpp)
target_include_directories(specquad_qe PUBLIC include PRIVATE src)
target_link_libraries(specquad_qe
  PUBLIC specquad_core Eigen3::Eigen
  PRIVATE BLAS::BLAS Threads::Threads SuiteSparse::cholmod SuiteSparse::umfpack SuiteSparse::amd SuiteSparse::colamd
          SuiteSparse::suitesparseconfig)
# Spectra (libspectra-dev) is header-only and installs into /usr/include.
find_path(SPECTRA_INCLUDE_DIR Spectra/SymGEigsShiftSolver.h REQUIRED)
target_include_directories(specquad_qe PRIVATE ${SPECTRA_INCLUDE_DIR})
specquad_add_lib_tests(qe)
if(TARGET test_qe)
  # test_supernodal_solve.cpp checks the solve kernels (src/) against CHOLMOD's own solve.
  target_include_directories(test_qe PRIVATE src)
  target_link_libraries(test_qe PRIVATE SuiteSparse::cholmod)
endif()
if(TARGET test_qe AND TARGET specquad_operators)
  # Cross-check of the tests' own cot Laplacian against the operators library.
  target_link_libraries(test_qe PRIVATE specquad_operators)
  target_compile_definitions(test_qe PRIVATE SPECQUAD_QE_TEST_WITH_OPERATORS)
endif()
