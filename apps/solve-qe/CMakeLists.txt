add_executable(solve-qe main.cpp qe_state.cpp)
target_link_libraries(solve-qe PRIVATE specquad_qe specquad_store specquad_core)
