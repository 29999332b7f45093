#include "write_report.hpp"

#include <fcntl.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstring>

#include "specquad/core/errors.hpp"

namespace specquad::apps {
namespace {

void write_all(int fd, const std::string& bytes, const std::filesystem::path& file) {
  std::size_t done = 0;
  while (done < bytes.size()) {
    const ssize_t n = ::write(fd, bytes.data() + done, bytes.size() - done);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) throw IoError(file.string() + ": cannot write: " + std::strerror(errno));
    done += static_cast<std::size_t>(n);
  }
  if (::fsync(fd) != 0) throw IoError(file.string() + ": fsync failed: " + std::strerror(errno));
}

}  // namespace

void write_json_atomically(const std::filesystem::path& file, const nlohmann::ordered_json& doc) {
  const std::filesystem::path temp = file.string() + ".tmp-" + std::to_string(::getpid());
  const int fd = ::open(temp.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
  if (fd < 0) throw IoError(temp.string() + ": cannot create: " + std::strerror(errno));
  try {
    write_all(fd, doc.dump(2) + "\n", temp);
  } catch (...) {
    ::close(fd);
    std::remove(temp.c_str());
    throw;
  }
  ::close(fd);
  if (std::rename(temp.c_str(), file.c_str()) != 0) {
    const std::string why = std::strerror(errno);
    std::remove(temp.c_str());
    throw IoError(file.string() + ": cannot rename " + temp.string() + " into place: " + why);
  }
}

}  // namespace specquad::apps
