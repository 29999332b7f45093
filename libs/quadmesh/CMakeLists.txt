# The final quad mesh as a value (QuadMesh) and as a state's arrays; shared by subdivide, the
# exporters and mesh-report.
add_library(specquad_quadmesh
  src/quad_mesh.cpp)
target_include_directories(specquad_quadmesh PUBLIC include)
target_link_libraries(specquad_quadmesh PUBLIC specquad_store specquad_core Eigen3::Eigen)
specquad_add_lib_tests(quadmesh)
