#include "specquad/testing/testing.hpp"

#include <unistd.h>
#include <atomic>
#include <cstdlib>
#include <fstream>

namespace specquad::testing {

std::filesystem::path source_dir() {
  if (const char* s = std::getenv("SPECQUAD_SOURCE_DIR")) return s;
  return std::filesystem::current_path();
}

std::filesystem::path example_mesh(const std::string& model) {
  return source_dir() / "examples" / model / (model + ".off");
}

ScratchDir::ScratchDir(const std::string& tag) {
  static std::atomic<int> counter{0};
  std::filesystem::path root = std::filesystem::temp_directory_path();
  if (const char* b = std::getenv("SPECQUAD_BINARY_DIR"))
    root = std::filesystem::path(b) / "scratch";
  path_ = root / (tag + "-" + std::to_string(::getpid()) + "-" + std::to_string(counter++));
  std::filesystem::remove_all(path_);
  std::filesystem::create_directories(path_);
}

ScratchDir::~ScratchDir() {
  std::error_code ec;
  std::filesystem::remove_all(path_, ec);
}

void write_text(const std::filesystem::path& file, const std::string& text) {
  std::ofstream out(file, std::ios::binary | std::ios::trunc);
  out << text;
}

}  // namespace specquad::testing
