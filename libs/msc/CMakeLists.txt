add_library(specquad_msc
  src/mesh_complex.cpp
  src/discrete_gradient.cpp
  src/separatrices.cpp
  src/simplify_by_persistence.cpp
  src/ms_cells.cpp
  src/morse_smale_complex.cpp
  src/msc_geometry.cpp
  src/local_amplitude.cpp)
target_include_directories(specquad_msc PUBLIC include)
target_link_libraries(specquad_msc PUBLIC specquad_mesh specquad_core Eigen3::Eigen)
specquad_add_lib_tests(msc)
if(TARGET test_msc)
  target_link_libraries(test_msc PRIVATE specquad_mesh)
endif()
