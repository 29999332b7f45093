#pragma once
// PNG files through libpng: 8-bit RGB, no time stamp or other variable chunks, so the same picture
// always gives the same bytes.

#include <filesystem>

#include "specquad/render/image.hpp"

namespace specquad::render {

/// Writes `image` as an 8-bit RGB PNG, atomically (a temporary sibling renamed into place, so a
/// reader never sees half a picture). Throws IoError if the file cannot be written.
void write_png(const std::filesystem::path& file, const Image& image);
/// Reads a PNG (any bit depth / colour type, converted to 8-bit RGB, alpha dropped).
/// Throws InvalidInput naming the file if it is not a readable PNG.
Image read_png(const std::filesystem::path& file);

}  // namespace specquad::render
