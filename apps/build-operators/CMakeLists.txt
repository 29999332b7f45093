add_executable(build-operators main.cpp ops_state.cpp)
target_link_libraries(build-operators PRIVATE specquad_operators specquad_store specquad_core)
