# The quality report of a quad mesh against its input surface (docs/QUALITY.md): valences, element
# shape, two-sided distance, feature alignment and size fidelity; used by mesh-report.
add_library(specquad_report
  src/surface_reference.cpp
  src/polygon_mesh.cpp
  src/valence.cpp
  src/scaled_jacobian.cpp
  src/corner_angles.cpp
  src/aspect_ratio.cpp
  src/element_shape.cpp
  src/hausdorff_distance.cpp
  src/feature_alignment.cpp
  src/size_fidelity.cpp
  src/read_polygon_obj.cpp
  src/snap_to_curves.cpp
  src/quality_report.cpp
  src/report_json.cpp)
target_include_directories(specquad_report PUBLIC include)
target_link_libraries(specquad_report PUBLIC specquad_spatial specquad_quadmesh specquad_store specquad_core
  Eigen3::Eigen nlohmann_json::nlohmann_json)
specquad_add_lib_tests(report)
