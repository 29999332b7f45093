add_executable(mesh-report main.cpp write_report.cpp)
target_link_libraries(mesh-report PRIVATE specquad_report specquad_quadmesh specquad_store
  specquad_core)
