add_library(specquad_store
  src/npy.cpp
  src/csr.cpp
  src/sha256.cpp
  src/state_writer.cpp
  src/state_reader.cpp
  src/vtu.cpp)
target_include_directories(specquad_store PUBLIC include)
target_link_libraries(specquad_store PUBLIC specquad_core Eigen3::Eigen nlohmann_json::nlohmann_json
  PRIVATE OpenSSL::Crypto)
specquad_add_lib_tests(store)
