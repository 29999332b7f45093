# Benchmark programs (speed is measured here, never in tests). Scripts: bench/run_*.sh.
add_executable(bench-qe-floor qe_floor.cpp)
target_link_libraries(bench-qe-floor PRIVATE specquad_qe specquad_store)
