# Pictures of states and meshes: an orthographic z-buffer rasteriser with supersampling, colour
# maps, a built-in bitmap font and PNG output (libpng).
find_package(PNG REQUIRED)
add_library(specquad_render
  src/color.cpp
  src/image.cpp
  src/framebuffer.cpp
  src/camera.cpp
  src/raster.cpp
  src/font.cpp
  src/colorbar.cpp
  src/png_io.cpp
  src/labels.cpp
  src/scene.cpp)
target_include_directories(specquad_render PUBLIC include)
target_link_libraries(specquad_render PUBLIC specquad_core Eigen3::Eigen PRIVATE PNG::PNG)
specquad_add_lib_tests(render)
