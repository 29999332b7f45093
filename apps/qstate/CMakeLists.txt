# qstate: inspect, verify and visualise any state directory.
add_executable(qstate main.cpp info.cpp vtu_export.cpp vtu_msc.cpp)
target_link_libraries(qstate PRIVATE specquad_store specquad_core)
