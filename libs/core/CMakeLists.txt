add_library(specquad_core
  src/errors.cpp
  src/phase_timer.cpp
  src/peak_memory.cpp
  src/log.cpp
  src/progress.cpp
  src/stage_main.cpp
  src/cli_checks.cpp
  src/capped_openmp_teams.cpp)
target_include_directories(specquad_core PUBLIC include)
target_link_libraries(specquad_core PUBLIC CLI11::CLI11 ${CMAKE_DL_LIBS})
target_compile_definitions(specquad_core PUBLIC SPECQUAD_VERSION="${PROJECT_VERSION}")
find_package(OpenMP REQUIRED COMPONENTS CXX)
target_link_libraries(specquad_core PRIVATE OpenMP::OpenMP_CXX)
specquad_add_lib_tests(core)
if(TARGET test_core)
  target_link_libraries(test_core PRIVATE OpenMP::OpenMP_CXX)
endif()
