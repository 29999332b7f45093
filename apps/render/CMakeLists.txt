add_executable(render main.cpp state_inputs.cpp display_mesh.cpp scenes.cpp picture.cpp)
target_link_libraries(render PRIVATE specquad_render specquad_quadmesh specquad_store specquad_core)
