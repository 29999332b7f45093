#include "specquad/render/png_io.hpp"

#include <png.h>

#include <unistd.h>

#include <cstdio>
#include <memory>
#include <vector>

#include "specquad/core/errors.hpp"

namespace specquad::render {
namespace {

using File = std::unique_ptr<std::FILE, int (*)(std::FILE*)>;

File open(const std::filesystem::path& file, const char* mode) {
  return File(std::fopen(file.c_str(), mode), &std::fclose);
}

/// Row pointers into an image's bytes (libpng's interface is not const-correct).
std::vector<png_bytep> rows_of(std::vector<std::uint8_t>& bytes, int width, int height) {
  std::vector<png_bytep> rows(height);
  for (int y = 0; y < height; ++y) rows[y] = bytes.data() + static_cast<std::size_t>(y) * width * 3;
  return rows;
}

/// Writes the PNG bytes of `image` to `file` (which is then complete or throws).
void write_png_file(const std::filesystem::path& file, const Image& image) {
  File f = open(file, "wb");
  if (!f) throw IoError(file.string() + ": cannot open for writing");
  png_structp png = png_create_write_struct(PNG_LIBPNG_VER_STRING, nullptr, nullptr, nullptr);
  png_infop info = png ? png_create_info_struct(png) : nullptr;
  if (!info) {
    png_destroy_write_struct(&png, nullptr);
    throw IoError(file.string() + ": libpng could not start");
  }
  std::vector<std::uint8_t> bytes = image.rgb;
  std::vector<png_bytep> rows = rows_of(bytes, image.width, image.height);
  if (setjmp(png_jmpbuf(png))) {
    png_destroy_write_struct(&png, &info);
    throw IoError(file.string() + ": writing the PNG failed");
  }
  png_init_io(png, f.get());
  png_set_IHDR(png, info, image.width, image.height, 8, PNG_COLOR_TYPE_RGB, PNG_INTERLACE_NONE,
               PNG_COMPRESSION_TYPE_DEFAULT, PNG_FILTER_TYPE_DEFAULT);
  png_set_compression_level(png, 3);  // fast; pictures compress well anyway
  png_write_info(png, info);
  png_write_image(png, rows.data());
  png_write_end(png, nullptr);
  png_destroy_write_struct(&png, &info);
  if (std::fflush(f.get()) != 0) throw IoError(file.string() + ": writing failed");
}

}  // namespace

void write_png(const std::filesystem::path& file, const Image& image) {
  std::filesystem::path temp = file;
  temp += ".tmp-" + std::to_string(::getpid());
  try {
    write_png_file(temp, image);
  } catch (...) {
    std::error_code ignored;
    std::filesystem::remove(temp, ignored);
    throw;
  }
  std::error_code ec;
  std::filesystem::rename(temp, file, ec);
  if (ec) {
    std::filesystem::remove(temp, ec);
    throw IoError(file.string() + ": cannot rename the finished picture into place");
  }
}

Image read_png(const std::filesystem::path& file) {
  File f = open(file, "rb");
  if (!f) throw InvalidInput(file.string() + ": cannot open");
  png_structp png = png_create_read_struct(PNG_LIBPNG_VER_STRING, nullptr, nullptr, nullptr);
  png_infop info = png ? png_create_info_struct(png) : nullptr;
  if (!info) {
    png_destroy_read_struct(&png, nullptr, nullptr);
    throw InvalidInput(file.string() + ": libpng could not start");
  }
  Image image;
  if (setjmp(png_jmpbuf(png))) {
    png_destroy_read_struct(&png, &info, nullptr);
    throw InvalidInput(file.string() + ": not a readable PNG");
  }
  png_init_io(png, f.get());
  png_read_png(png, info,
               PNG_TRANSFORM_STRIP_16 | PNG_TRANSFORM_PACKING | PNG_TRANSFORM_EXPAND |
                   PNG_TRANSFORM_STRIP_ALPHA | PNG_TRANSFORM_GRAY_TO_RGB,
               nullptr);
  image.width = static_cast<int>(png_get_image_width(png, info));
  image.height = static_cast<int>(png_get_image_height(png, info));
  png_bytepp rows = png_get_rows(png, info);
  image.rgb.resize(static_cast<std::size_t>(image.width) * image.height * 3);
  for (int y = 0; y < image.height; ++y)
    std::copy(rows[y], rows[y] + image.width * 3,
              image.rgb.begin() + static_cast<std::size_t>(y) * image.width * 3);
  png_destroy_read_struct(&png, &info, nullptr);
  return image;
}

}  // namespace specquad::render
