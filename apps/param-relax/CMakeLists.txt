add_executable(param-relax main.cpp)
target_link_libraries(param-relax PRIVATE specquad_param specquad_store specquad_core)
