# Helpers shared by the unit tests of every library (paths to examples, temporary directories).
add_library(specquad_testing src/testing.cpp)
target_include_directories(specquad_testing PUBLIC include)
target_link_libraries(specquad_testing PUBLIC Eigen3::Eigen)
