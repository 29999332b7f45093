# Core libraries, in dependency order. Each: include/specquad/<name>/*.hpp, src/*.cpp, tests/*.cpp.
add_subdirectory(core)
add_subdirectory(testing)
add_subdirectory(store)
add_subdirectory(mesh)
add_subdirectory(features)
add_subdirectory(prep)
add_subdirectory(operators)
add_subdirectory(qe)
