# subdivide: the final quad mesh from the relaxed parameterisation (resampling, Catmull-Clark
# with creases and projection onto the input surface).
add_library(specquad_subdivide
  src/resample_layout.cpp
  src/catmull_clark.cpp
  src/untangle.cpp
  src/refine_and_untangle.cpp
  src/balance_curve_chords.cpp
  src/align_curve_vertices.cpp
  src/curve_polyline.cpp
  src/curve_slide.cpp
  src/remove_doublets.cpp
  src/reflex_corners.cpp
  src/surface_places.cpp
  src/rotate_singularities.cpp)
target_include_directories(specquad_subdivide PUBLIC include)
target_link_libraries(specquad_subdivide PUBLIC specquad_param specquad_spatial specquad_quadmesh specquad_core
  Eigen3::Eigen)
specquad_add_lib_tests(subdivide)
