add_library(specquad_mesh
  src/edge_topology.cpp
  src/read_polygon_soup.cpp   # the only translation unit that includes CGAL
  src/text_scan.cpp           # pre-scanners that guard CGAL's readers (soup_scan.hpp)
  src/scan_off.cpp
  src/scan_obj.cpp
  src/scan_ply.cpp
  src/scan_stl.cpp
  src/write_mesh.cpp
  src/clean_mesh.cpp
  src/triangulate_polygon.cpp
  src/mesh_checks.cpp
  src/weld_vertices.cpp
  src/normalise.cpp)
target_include_directories(specquad_mesh PUBLIC include)
target_link_libraries(specquad_mesh PUBLIC specquad_core Eigen3::Eigen)
find_package(CGAL 5.5 REQUIRED)
target_link_libraries(specquad_mesh PRIVATE CGAL::CGAL)
specquad_add_lib_tests(mesh)
