add_library(specquad_features
  src/detect_features.cpp
  src/build_feature_graph.cpp
  src/read_feature_edges.cpp
  src/density.cpp
  src/curvature.cpp
  src/geodesic_distance.cpp
  src/refine.cpp
  src/delaunay_flips.cpp
  src/prune_features.cpp
  src/thin_corners.cpp
  src/symmetry_seams.cpp
  src/curve_regions.cpp
  src/isotropic_remesh.cpp)   # the only translation unit here that includes CGAL
target_include_directories(specquad_features PUBLIC include)
target_link_libraries(specquad_features PUBLIC specquad_mesh specquad_core Eigen3::Eigen
  PRIVATE specquad_store specquad_spatial specquad_operators)
find_package(CGAL 5.5 REQUIRED)
target_link_libraries(specquad_features PRIVATE CGAL::CGAL)
specquad_add_lib_tests(features)
