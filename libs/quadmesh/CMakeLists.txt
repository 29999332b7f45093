# The final quad mesh as a value (QuadMesh) and as a state's arrays; shared by subdivide, the
# exporters and mesh-report.
add_library(specquad_quadmesh
  src/quad_mesh.cpp
  src/number_text.cpp
  src/export_check.cpp
  src/curve_groups.cpp
  src/quad_obj.cpp
  src/quad_ply.cpp
  src/quad_vtu.cpp
  src/quad_msh.cpp
  src/quad_inp.cpp)
target_include_directories(specquad_quadmesh PUBLIC include)
target_link_libraries(specquad_quadmesh PUBLIC specquad_store specquad_core Eigen3::Eigen)
specquad_add_lib_tests(quadmesh)

# Gmsh loads the exported .msh (Catch2 tests tagged [.gmsh], hidden from test discovery).
if(SPECQUAD_BUILD_TESTS)
  add_test(NAME "quadmesh: gmsh loads the exported msh" COMMAND test_quadmesh "[gmsh]" --warn NoTests)
  set_tests_properties("quadmesh: gmsh loads the exported msh" PROPERTIES
    TIMEOUT 180
    WORKING_DIRECTORY ${CMAKE_SOURCE_DIR}
    ENVIRONMENT "SPECQUAD_SOURCE_DIR=${CMAKE_SOURCE_DIR};SPECQUAD_BINARY_DIR=${CMAKE_BINARY_DIR}")
endif()
