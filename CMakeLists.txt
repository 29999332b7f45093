cmake_minimum_required(VERSION 3.25)
project(specquad VERSION 0.1.0 LANGUAGES C CXX)

# Spectral quadrangulation with feature-curve alignment and element size control
# (Ling et al., ACM TOG 2014). See README.md for users, docs/DESIGN.md for developers.

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()
set(CMAKE_CXX_FLAGS_RELEASE "-O2 -DNDEBUG")
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
add_compile_options(-Wall -Wextra -Wno-unused-parameter)

option(SPECQUAD_BUILD_TESTS "Build the Catch2 unit tests and the ctest integration tests" ON)

find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(nlohmann_json 3 REQUIRED)
find_package(CLI11 REQUIRED)
find_package(OpenSSL REQUIRED COMPONENTS Crypto)
find_package(Threads REQUIRED)

include(cmake/SuiteSparse.cmake)

if(SPECQUAD_BUILD_TESTS)
  find_package(Catch2 2 REQUIRED)
  include(CTest)
  include(Catch)
  # Debian's interpreter, which has python3-jsonschema (a pyenv or venv python may not).
  if(EXISTS /usr/bin/python3 AND NOT Python3_EXECUTABLE)
    set(Python3_EXECUTABLE /usr/bin/python3)
  endif()
  find_package(Python3 REQUIRED COMPONENTS Interpreter)
endif()

# A library's tests: one Catch2 executable per library, registered with ctest.
function(specquad_add_lib_tests lib)
  if(SPECQUAD_BUILD_TESTS)
    file(GLOB test_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/tests/*.cpp)
    if(test_sources)
      add_executable(test_${lib} ${test_sources})
      target_link_libraries(test_${lib} PRIVATE specquad_${lib} specquad_testing Catch2::Catch2)
      set_target_properties(test_${lib} PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/tests)
      catch_discover_tests(test_${lib} TEST_PREFIX "${lib}: "
        WORKING_DIRECTORY ${CMAKE_SOURCE_DIR}
        PROPERTIES ENVIRONMENT "SPECQUAD_SOURCE_DIR=${CMAKE_SOURCE_DIR};SPECQUAD_BINARY_DIR=${CMAKE_BINARY_DIR}")
    endif()
  endif()
endfunction()

add_subdirectory(libs)
add_subdirectory(apps)
add_subdirectory(bench)
if(SPECQUAD_BUILD_TESTS)
  add_subdirectory(tests)
endif()
