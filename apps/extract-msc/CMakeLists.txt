add_executable(extract-msc main.cpp msc_state.cpp)
target_link_libraries(extract-msc PRIVATE specquad_msc specquad_store specquad_core)
