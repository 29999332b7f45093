// StateReader: opens a committed state and checks every file it hands out against the manifest.

#include <deque>
#include <fstream>
#include <set>
#include <span>

#include "specquad/core/errors.hpp"
#include "specquad/store/sha256.hpp"
#include "specquad/store/state.hpp"

namespace specquad::store {
namespace fs = std::filesystem;
namespace {

fs::path strip_trailing_separator(fs::path p) {
  if (!p.has_filename() && p.has_parent_path() && p != p.root_path()) p = p.parent_path();
  return p;
}

/// The bytes of a file, in the buffer the caller keeps (an array's data is parsed in place).
template <class Bytes>
Bytes read_whole_file(const fs::path& file) {
  std::ifstream in(file, std::ios::binary | std::ios::ate);
  if (!in) throw InvalidInput(file.string() + ": cannot open for reading");
  const std::streamoff size = in.tellg();
  in.seekg(0);
  Bytes bytes(static_cast<std::size_t>(size), 0);
  in.read(reinterpret_cast<char*>(bytes.data()), size);
  if (in.gcount() != size) throw InvalidInput(file.string() + ": read failed");
  return bytes;
}

/// Checks the keys every consumer of a manifest relies on; throws InvalidInput naming the key.
void check_manifest_shape(const Json& m, const std::string& label) {
  if (!m.is_object()) throw InvalidInput(label + ": not a JSON object");
  auto require = [&](const char* key, bool ok) {
    if (!m.contains(key)) throw InvalidInput(label + ": missing key '" + key + "'");
    if (!ok) throw InvalidInput(label + ": key '" + key + "' has the wrong type");
  };
  require("stage", m.contains("stage") && m["stage"].is_string());
  require("parameters", m.contains("parameters") && m["parameters"].is_object());
  require("metrics", m.contains("metrics") && m["metrics"].is_object());
  require("inputs", m.contains("inputs") && m["inputs"].is_array());
  require("outputs", m.contains("outputs") && m["outputs"].is_array());
  for (const auto& out : m["outputs"]) {
    for (const char* key : {"name", "file", "sha256"})
      if (!out.is_object() || !out.contains(key) || !out[key].is_string())
        throw InvalidInput(label + ": an output lacks a string '" + key + "'");
    const std::string file = out["file"];
    if (file.find('/') != std::string::npos || file == "." || file == "..")
      throw InvalidInput(label + ": output file '" + file + "' is not a plain file name");
  }
  for (const auto& in : m["inputs"])
    for (const char* key : {"name", "kind", "path", "sha256"})
      if (!in.is_object() || !in.contains(key) || !in[key].is_string())
        throw InvalidInput(label + ": an input lacks a string '" + key + "'");
}

/// The SHA-256 of `file` now, or "missing" if it is gone.
std::string current_hash(const fs::path& file) {
  std::error_code ec;
  if (!fs::is_regular_file(file, ec)) return "missing";
  try {
    return sha256_file(file);
  } catch (const InvalidInput&) {
    return "unreadable";
  }
}

void compare(const fs::path& file, const std::string& expected, std::vector<HashMismatch>& out) {
  const std::string actual = current_hash(file);
  if (actual != expected) out.push_back({file.string(), expected, actual});
}

}  // namespace

StateReader::StateReader(std::filesystem::path dir)
    : dir_(strip_trailing_separator(std::move(dir))) {
  const fs::path file = dir_ / "manifest.json";
  std::error_code ec;
  if (!fs::is_regular_file(file, ec))
    throw InvalidInput(dir_.string() + ": not a state (no manifest.json)");
  const std::string text = read_whole_file<std::string>(file);
  manifest_sha256_ = sha256_bytes(text.data(), text.size());
  try {
    manifest_ = Json::parse(text);
  } catch (const Json::parse_error& e) {
    throw InvalidInput(file.string() + ": not valid JSON (" + e.what() + ")");
  }
  check_manifest_shape(manifest_, file.string());
}

std::string StateReader::stage() const {
  return manifest_.at("stage").get<std::string>();
}

bool StateReader::has_output(const std::string& name) const {
  for (const auto& out : manifest_.at("outputs"))
    if (out.at("name") == name) return true;
  return false;
}

const Json& StateReader::output_entry(const std::string& name) const {
  for (const auto& out : manifest_.at("outputs"))
    if (out.at("name") == name) return out;
  throw InvalidInput(dir_.string() + ": state (" + stage() + ") has no output '" + name + "'");
}

std::vector<std::uint8_t> StateReader::checked_bytes(const Json& entry) const {
  const fs::path file = dir_ / entry.at("file").get<std::string>();
  std::error_code ec;
  if (!fs::is_regular_file(file, ec))
    throw InvalidInput(file.string() + " is missing from the state; rerun the stage that wrote " +
                       dir_.string() + " (" + stage() + ")");
  std::vector<std::uint8_t> bytes = read_whole_file<std::vector<std::uint8_t>>(file);
  if (sha256_bytes(bytes.data(), bytes.size()) != entry.at("sha256").get<std::string>())
    throw InvalidInput(file.string() +
                       " changed since the state was written (sha256 mismatch); rerun the stage "
                       "that wrote " +
                       dir_.string() + " (" + stage() + ")");
  return bytes;
}

NpyArray StateReader::read_array(const std::string& name) const {
  const Json& entry = output_entry(name);
  const std::string label = (dir_ / entry.at("file").get<std::string>()).string();
  if (entry.value("format", "") != "npy") throw InvalidInput(label + ": not an .npy output");
  NpyArray a = parse_npy(checked_bytes(entry), label);
  if (entry.contains("dtype") && entry["dtype"] != dtype_name(a.dtype))
    throw InvalidInput(label + ": dtype " + dtype_name(a.dtype) + " differs from the manifest's " +
                       entry["dtype"].dump());
  if (entry.contains("shape") && entry["shape"] != Json(a.shape))
    throw InvalidInput(label + ": shape " + Json(a.shape).dump() + " differs from the manifest's " +
                       entry["shape"].dump());
  return a;
}

SparseMatrix StateReader::read_csr(const std::string& name) const {
  const Json& entry = output_entry(name + ".indptr");
  const std::string label = (dir_ / name).string() + " (CSR)";
  if (!entry.contains("csr") || !entry["csr"].contains("shape") ||
      entry["csr"]["shape"].size() != 2)
    throw InvalidInput(label + ": the manifest records no CSR shape for '" + name + "'");
  const std::int64_t rows = entry["csr"]["shape"][0].get<std::int64_t>();
  const std::int64_t cols = entry["csr"]["shape"][1].get<std::int64_t>();
  return csr_from_arrays(read_array(name + ".indptr"), read_array(name + ".indices"),
                         read_array(name + ".data"), rows, cols, label);
}

std::string StateReader::read_file(const std::string& name) const {
  const std::vector<std::uint8_t> bytes = checked_bytes(output_entry(name));
  return std::string(bytes.begin(), bytes.end());
}

std::optional<StateReader> StateReader::input_state(const std::string& name) const {
  for (const auto& in : manifest_.at("inputs")) {
    if (in.at("kind") != "state" || in.at("name") != name) continue;
    fs::path path = in.at("path").get<std::string>();
    if (path.is_relative()) path = (dir_ / path).lexically_normal();
    StateReader upstream(path);
    if (upstream.manifest_sha256() != in.at("sha256").get<std::string>())
      throw InvalidInput(path.string() + "/manifest.json changed since " + dir_.string() +
                         " was written from it (sha256 mismatch); rerun the stage that wrote " +
                         dir_.string() + " (" + stage() + ")");
    return upstream;
  }
  return std::nullopt;
}

std::optional<StateReader> StateReader::find_upstream(const std::string& stage_name) const {
  // Breadth first, so the nearest state of that stage wins; `seen` guards against cycles.
  std::deque<StateReader> queue{*this};
  std::set<std::string> seen{fs::weakly_canonical(dir_).string()};
  while (!queue.empty()) {
    const StateReader current = std::move(queue.front());
    queue.pop_front();
    for (const auto& in : current.manifest().at("inputs")) {
      if (in.at("kind") != "state") continue;
      std::optional<StateReader> next = current.input_state(in.at("name").get<std::string>());
      if (!seen.insert(fs::weakly_canonical(next->dir()).string()).second) continue;
      if (next->stage() == stage_name) return next;
      queue.push_back(std::move(*next));
    }
  }
  return std::nullopt;
}

std::vector<HashMismatch> StateReader::verify_outputs() const {
  std::vector<HashMismatch> mismatches;
  for (const auto& out : manifest_.at("outputs"))
    compare(dir_ / out.at("file").get<std::string>(), out.at("sha256").get<std::string>(),
            mismatches);
  return mismatches;
}

std::vector<HashMismatch> StateReader::verify_inputs() const {
  std::vector<HashMismatch> mismatches;
  for (const auto& in : manifest_.at("inputs")) {
    fs::path path = in.at("path").get<std::string>();
    if (in.at("kind") != "state") {
      compare(path, in.at("sha256").get<std::string>(),
              mismatches);  // relative paths: to the current directory
      continue;
    }
    if (path.is_relative()) path = (dir_ / path).lexically_normal();
    compare(path / "manifest.json", in.at("sha256").get<std::string>(), mismatches);
    if (in.contains("files") && in["files"].is_object())
      for (const auto& [file, hash] : in["files"].items())
        compare(path / file, hash.get<std::string>(), mismatches);
  }
  return mismatches;
}

}  // namespace specquad::store
