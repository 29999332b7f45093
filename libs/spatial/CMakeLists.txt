# Spatial queries on meshes: an AABB tree and closest points on triangles, segments and triangle
# meshes (mesh-report's distances, subdivide's projection onto the input surface).
add_library(specquad_spatial
  src/aabb_tree.cpp
  src/closest_point.cpp)
target_include_directories(specquad_spatial PUBLIC include)
target_link_libraries(specquad_spatial PUBLIC Eigen3::Eigen)
specquad_add_lib_tests(spatial)
