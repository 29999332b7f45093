#pragma once
// Helpers for unit tests: where the examples are, and scratch directories that clean up.

#include <filesystem>
#include <string>

namespace specquad::testing {

/// The repository root (SPECQUAD_SOURCE_DIR, set by ctest; else the current directory).
std::filesystem::path source_dir();

/// examples/<model>/<model>.off, e.g. example_mesh("square").
std::filesystem::path example_mesh(const std::string& model);

/// A fresh empty directory under the build tree, removed when the object goes out of scope.
class ScratchDir {
 public:
  explicit ScratchDir(const std::string& tag);
  ~ScratchDir();
  ScratchDir(const ScratchDir&) = delete;
  ScratchDir& operator=(const ScratchDir&) = delete;
  const std::filesystem::path& path() const { return path_; }
  std::filesystem::path operator/(const std::string& name) const { return path_ / name; }

 private:
  std::filesystem::path path_;
};

/// Writes `text` to `file` (creating or truncating it).
void write_text(const std::filesystem::path& file, const std::string& text);

}  // namespace specquad::testing
