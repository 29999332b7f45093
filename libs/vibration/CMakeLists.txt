# Vibration enhancement (paper sec. 3.4, eqs. 15-19): amplitudes, residuals, damped Gauss-Newton.
add_library(specquad_vibration
  src/amplitude.cpp
  src/enhance_vibration.cpp)
target_include_directories(specquad_vibration PUBLIC include)
target_link_libraries(specquad_vibration PUBLIC specquad_qe specquad_core Eigen3::Eigen)
specquad_add_lib_tests(vibration)
if(TARGET test_vibration)
  target_link_libraries(test_vibration PRIVATE specquad_operators)
endif()
