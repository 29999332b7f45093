add_library(specquad_operators
  src/cotangent_laplacian.cpp
  src/vertex_fans.cpp
  src/local_chart.cpp
  src/quadratic_fit.cpp
  src/derivative_stencils.cpp
  src/curve_constraints.cpp
  src/independent_rows.cpp
  src/vertex_frames.cpp
  src/build_operators.cpp)
target_include_directories(specquad_operators PUBLIC include)
target_link_libraries(specquad_operators PUBLIC specquad_core Eigen3::Eigen
  PRIVATE SuiteSparse::spqr SuiteSparse::cholmod SuiteSparse::suitesparseconfig
)
find_package(OpenMP REQUIRED COMPONENTS CXX)
target_link_libraries(specquad_operators PRIVATE OpenMP::OpenMP_CXX)
specquad_add_lib_tests(operators)
