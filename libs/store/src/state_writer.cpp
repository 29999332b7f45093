// StateWriter: a state is built in a temporary sibling directory and renamed into place.

#include <fcntl.h>
#include <signal.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <csignal>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <fstream>

#include "specquad/core/errors.hpp"
#include "specquad/core/log.hpp"
#include "specquad/core/peak_memory.hpp"
#include "specquad/store/sha256.hpp"
#include "specquad/store/state.hpp"

namespace specquad::store {
namespace fs = std::filesystem;
namespace {

std::string errno_text() {
  return std::strerror(errno);
}

/// `p` without a trailing separator ("out/prep/" -> "out/prep").
fs::path strip_trailing_separator(fs::path p) {
  p = p.lexically_normal();
  if (!p.has_filename() && p.has_parent_path() && p != p.root_path()) p = p.parent_path();
  return p;
}

fs::path absolute_parent(const fs::path& out_dir) {
  return strip_trailing_separator(fs::absolute(out_dir)).parent_path();
}

std::string state_name(const fs::path& out_dir) {
  return strip_trailing_separator(fs::absolute(out_dir)).filename().string();
}

std::string temp_prefix(const std::string& name) {
  return "." + name + ".tmp-";
}

/// Removes `<parent>/.<name>.tmp-<pid>[.old]` directories whose process no longer runs (or is us).
void remove_stale_temps(const fs::path& parent, const std::string& name) {
  const std::string prefix = temp_prefix(name);
  std::vector<fs::path> stale;
  std::error_code ec;
  for (const auto& entry : fs::directory_iterator(parent, ec)) {
    std::string rest = entry.path().filename().string();
    if (rest.rfind(prefix, 0) != 0) continue;
    rest = rest.substr(prefix.size());
    if (rest.size() > 4 && rest.compare(rest.size() - 4, 4, ".old") == 0)
      rest.resize(rest.size() - 4);
    if (rest.empty() || rest.size() > 9 ||
        rest.find_first_not_of("0123456789") != std::string::npos)
      continue;
    const pid_t pid = static_cast<pid_t>(std::stol(rest));
    if (pid == ::getpid() || (::kill(pid, 0) == -1 && errno == ESRCH))
      stale.push_back(entry.path());
  }
  for (const auto& dir : stale) {
    fs::remove_all(dir, ec);
    if (ec)
      log_warning("cannot remove stale temporary directory " + dir.string() + ": " + ec.message());
    else
      log_detail("removed stale temporary directory " + dir.string());
  }
}

/// Refuses to replace anything that is not a state (or an empty directory) at `out_dir`.
void check_replaceable(const fs::path& out_dir) {
  std::error_code ec;
  const fs::file_status st = fs::symlink_status(out_dir, ec);
  if (!fs::exists(st)) return;
  if (fs::is_symlink(st))
    throw InvalidInput(out_dir.string() + ": is a symbolic link; refusing to replace it");
  if (!fs::is_directory(st))
    throw InvalidInput(out_dir.string() +
                       ": exists and is not a directory; refusing to replace it");
  if (!fs::exists(out_dir / "manifest.json") && !fs::is_empty(out_dir, ec))
    throw InvalidInput(out_dir.string() +
                       ": exists and is not a state (no manifest.json); refusing to replace it");
}

void write_bytes(const fs::path& file, const void* data, std::size_t size,
                 const void* more = nullptr, std::size_t more_size = 0) {
  std::ofstream out(file, std::ios::binary | std::ios::trunc);
  if (!out) throw IoError(file.string() + ": cannot open for writing");
  out.write(static_cast<const char*>(data), static_cast<std::streamsize>(size));
  if (more_size) out.write(static_cast<const char*>(more), static_cast<std::streamsize>(more_size));
  out.close();
  if (!out) throw IoError(file.string() + ": write failed");
}

void fsync_path(const fs::path& p, bool directory) {
  const int fd = ::open(p.c_str(), O_RDONLY | O_CLOEXEC | (directory ? O_DIRECTORY : 0));
  if (fd < 0) throw IoError(p.string() + ": cannot open to sync: " + errno_text());
  const int rc = ::fsync(fd);
  const std::string why = rc != 0 ? errno_text() : "";
  ::close(fd);
  if (rc != 0) throw IoError(p.string() + ": fsync failed: " + why);
}

/// Flushes every file and directory under `dir` (and `dir` itself) to disk.
void sync_tree(const fs::path& dir) {
  for (const auto& entry : fs::recursive_directory_iterator(dir)) {
    if (entry.is_regular_file()) fsync_path(entry.path(), false);
    if (entry.is_directory()) fsync_path(entry.path(), true);
  }
  fsync_path(dir, true);
}

/// Moves `temp` to `out_dir`. If a state is already there, swaps the two atomically and returns
/// the path now holding the old state (to be removed); otherwise returns an empty path.
fs::path move_into_place(const fs::path& temp, const fs::path& out_dir) {
  std::error_code ec;
  if (!fs::exists(fs::symlink_status(out_dir, ec))) {
    if (std::rename(temp.c_str(), out_dir.c_str()) != 0)
      throw IoError(out_dir.string() + ": cannot rename " + temp.string() +
                    " into place: " + errno_text());
    return {};
  }
  check_replaceable(out_dir);
  if (::renameat2(AT_FDCWD, temp.c_str(), AT_FDCWD, out_dir.c_str(), RENAME_EXCHANGE) == 0)
    return temp;
  if (errno != EINVAL && errno != ENOSYS)
    throw IoError(out_dir.string() + ": cannot swap in the new state: " + errno_text());
  // The file system cannot exchange: move the old state aside first (not atomic, but a crash
  // leaves either the old state or the new one at out_dir plus a stale temporary).
  const fs::path old = temp.string() + ".old";
  if (std::rename(out_dir.c_str(), old.c_str()) != 0)
    throw IoError(out_dir.string() + ": cannot move the old state aside: " + errno_text());
  if (std::rename(temp.c_str(), out_dir.c_str()) != 0) {
    const std::string why = errno_text();
    std::rename(old.c_str(), out_dir.c_str());  // put the old state back
    throw IoError(out_dir.string() + ": cannot rename the new state into place: " + why);
  }
  return old;
}

void check_plain_name(const std::string& what, const std::string& name) {
  if (name.empty() || name.find('/') != std::string::npos || name[0] == '.' ||
      name == "manifest.json")
    throw std::invalid_argument("StateWriter: invalid " + what + " '" + name + "'");
}

}  // namespace

StateWriter::StateWriter(std::filesystem::path out_dir, std::string stage, const PhaseTimer& timer,
                         std::string command, Json parameters)
    : StateWriter(std::move(out_dir), std::move(stage)) {
  timer_ = timer;
  timer_.start("write state");
  command_ = std::move(command);
  parameters_ = std::move(parameters);
}

StateWriter::StateWriter(std::filesystem::path out_dir, std::string stage)
    : out_dir_(strip_trailing_separator(std::move(out_dir))),
      stage_(std::move(stage)),
      timer_(stage_) {
  const std::string name = state_name(out_dir_);
  if (name.empty() || name == "." || name == "..")
    throw InvalidInput(out_dir_.string() + ": not a usable state directory name");
  check_replaceable(out_dir_);
  const fs::path parent = absolute_parent(out_dir_);
  std::error_code ec;
  fs::create_directories(parent, ec);
  if (ec) throw IoError(parent.string() + ": cannot create directory: " + ec.message());
  remove_stale_temps(parent, name);
  temp_dir_ = parent / (temp_prefix(name) + std::to_string(::getpid()));
  if (!fs::create_directory(temp_dir_, ec) || ec)
    throw IoError(temp_dir_.string() + ": cannot create temporary directory: " +
                  (ec ? ec.message() : "it already exists"));
}

StateWriter::~StateWriter() {
  if (committed_ || temp_dir_.empty()) return;
  std::error_code ec;
  fs::remove_all(temp_dir_, ec);
}

void StateWriter::add_input_file(const std::string& name, const std::filesystem::path& file) {
  Json entry;
  entry["name"] = name;
  entry["kind"] = "file";
  entry["path"] = file.string();
  entry["sha256"] = sha256_file(file);
  inputs_.push_back(std::move(entry));
}

void StateWriter::add_input_state(const std::string& name, const StateReader& state) {
  fs::path rel = fs::relative(fs::absolute(state.dir()), fs::absolute(out_dir_));
  if (rel.empty()) rel = fs::absolute(state.dir()).lexically_normal();
  Json files = Json::object();
  for (const auto& out : state.manifest().at("outputs"))
    files[out.at("file").get<std::string>()] = out.at("sha256");
  Json entry;
  entry["name"] = name;
  entry["kind"] = "state";
  entry["path"] = rel.string();
  entry["stage"] = state.stage();
  entry["sha256"] = state.manifest_sha256();
  entry["files"] = std::move(files);
  inputs_.push_back(std::move(entry));
}

void StateWriter::write_array(const std::string& name, const NpyArray& a) {
  const std::string file = name + ".npy";
  check_new_output(name, file);
  // Header and data straight from the array: no serialised copy of the data.
  const std::vector<std::uint8_t> header = npy_header(a);
  write_bytes(temp_dir_ / file, header.data(), header.size(), a.data.data(), a.data.size());
  Json entry;
  entry["name"] = name;
  entry["file"] = file;
  entry["format"] = "npy";
  entry["dtype"] = dtype_name(a.dtype);
  entry["shape"] = a.shape;
  entry["sha256"] = sha256_bytes(header.data(), header.size(), a.data.data(), a.data.size());
  record_output(std::move(entry));
  maybe_fault(name);
}

void StateWriter::write_csr(const std::string& name, const SparseMatrix& m) {
  const std::array<std::string, 3> suffixes = {".indptr", ".indices", ".data"};
  for (const auto& suffix : suffixes) check_new_output(name + suffix, name + suffix + ".npy");
  const std::array<NpyArray, 3> parts = csr_arrays(m);
  for (std::size_t i = 0; i < 3; ++i) {
    write_array(name + suffixes[i], parts[i]);
    outputs_.back()["csr"] = {
        {"matrix", name},
        {"shape", {static_cast<std::int64_t>(m.rows()), static_cast<std::int64_t>(m.cols())}},
        {"nnz", parts[1].size()}};
  }
  maybe_fault(name);
}

void StateWriter::write_file(const std::string& name, const std::string& file_name,
                             const std::string& bytes, const std::string& format) {
  check_new_output(name, file_name);
  write_bytes(temp_dir_ / file_name, bytes.data(), bytes.size());
  record_file(name, file_name, format);
}

void StateWriter::record_file(const std::string& name, const std::string& file_name,
                              const std::string& format) {
  check_new_output(name, file_name);
  Json entry;
  entry["name"] = name;
  entry["file"] = file_name;
  entry["format"] = format;
  entry["sha256"] = sha256_file(temp_dir_ / file_name);
  record_output(std::move(entry));
  maybe_fault(name);
}

void StateWriter::record_output(Json entry) {
  check_new_output(entry.at("name"), entry.at("file"));
  outputs_.push_back(std::move(entry));
}

void StateWriter::check_new_output(const std::string& name, const std::string& file_name) const {
  check_plain_name("output name", name);
  check_plain_name("file name", file_name);
  for (const auto& out : outputs_) {
    if (out.at("name") == name)
      throw std::invalid_argument("StateWriter: output '" + name + "' written twice");
    if (out.at("file") == file_name)
      throw std::invalid_argument("StateWriter: file '" + file_name + "' written twice");
  }
}

void StateWriter::maybe_fault(const std::string& name) const {
  const char* fault = std::getenv("SPECQUAD_FAULT_AFTER");
  if (fault && name == fault) std::raise(SIGKILL);
}

void StateWriter::commit() {
  if (committed_) throw std::logic_error("StateWriter::commit called twice");
  fs::path old_state;
  try {
    timer_.stop();
    Json timings = Json::object();
    for (const auto& [phase, seconds] : timer_.phases()) timings[phase] = seconds;
    timings["total"] = timer_.total_seconds();
    Json manifest;
    manifest["schema_version"] = kSchemaVersion;
    manifest["stage"] = stage_;
    manifest["tool_version"] = SPECQUAD_VERSION;
    manifest["command"] = command_;
    manifest["parameters"] = parameters_;
    manifest["inputs"] = inputs_;
    manifest["outputs"] = outputs_;
    manifest["timings"] = std::move(timings);
    manifest["peak_memory_bytes"] = peak_memory_bytes();
    manifest["metrics"] = metrics_;
    const std::string text = manifest.dump(2, ' ', false, Json::error_handler_t::replace) + "\n";
    write_bytes(temp_dir_ / "manifest.json", text.data(), text.size());
    sync_tree(temp_dir_);
    old_state = move_into_place(temp_dir_, out_dir_);
    committed_ = true;
  } catch (const fs::filesystem_error& e) {
    std::error_code ec;
    fs::remove_all(temp_dir_, ec);
    throw IoError(out_dir_.string() + ": " + e.what());
  } catch (...) {
    std::error_code ec;
    fs::remove_all(temp_dir_, ec);
    throw;
  }
  try {
    fsync_path(absolute_parent(out_dir_), true);
  } catch (const IoError& e) {
    log_warning(e.what());
  }
  if (!old_state.empty()) {
    std::error_code ec;
    fs::remove_all(old_state, ec);
    if (ec)
      log_warning("cannot remove the replaced state " + old_state.string() + ": " + ec.message());
  }
}

}  // namespace specquad::store
