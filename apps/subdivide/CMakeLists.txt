add_executable(subdivide main.cpp)
target_link_libraries(subdivide PRIVATE specquad_subdivide specquad_quadmesh specquad_store
  specquad_core)
