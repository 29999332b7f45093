add_library(specquad_core
  src/errors.cpp
  src/phase_timer.cpp
  src/peak_memory.cpp
  src/log.cpp
  src/progress.cpp
  src/stage_main.cpp
  src/cli_checks.cpp)
target_include_directories(specquad_core PUBLIC include)
target_link_libraries(specquad_core PUBLIC CLI11::CLI11 ${CMAKE_DL_LIBS})
target_compile_definitions(specquad_core PUBLIC SPECQUAD_VERSION="${PROJECT_VERSION}")
specquad_add_lib_tests(core)
