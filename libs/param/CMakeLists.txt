# param-relax: per-cell harmonic maps onto the unit square, glued into one seamless
# parameterisation and relaxed (docs/DESIGN.md, "param-relax").
add_library(specquad_param
  src/barycentric_subdivision.cpp
  src/square_map.cpp
  src/cell_patches.cpp
  src/harmonic_weights.cpp
  src/cell_parameterisation.cpp
  src/seamless_relaxation.cpp
  src/relabel.cpp
  src/param_locator.cpp
  src/merged_arcs.cpp
  src/relax_parameterisation.cpp)
target_include_directories(specquad_param PUBLIC include)
target_link_libraries(specquad_param PUBLIC specquad_mesh specquad_store specquad_core Eigen3::Eigen
  PRIVATE SuiteSparse::cholmod)
find_package(OpenMP REQUIRED COMPONENTS CXX)
target_link_libraries(specquad_param PRIVATE OpenMP::OpenMP_CXX)
specquad_add_lib_tests(param)
