add_executable(prep-features main.cpp prep_state.cpp)
target_link_libraries(prep-features PRIVATE specquad_prep specquad_store specquad_mesh specquad_core)
