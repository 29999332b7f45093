#pragma once
// A state: a directory of arrays (.npy, CSR triples) and other files plus manifest.json
// (PIPELINE.md, "States"). StateWriter builds one in a temporary sibling directory and renames it
// into place on commit(), so a crash never leaves a half-written state. StateReader opens one and
// refuses any file whose bytes no longer match the SHA-256 its manifest recorded.

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "specquad/core/phase_timer.hpp"
#include "specquad/store/csr.hpp"
#include "specquad/store/npy.hpp"

namespace specquad::store {

using Json = nlohmann::ordered_json;

/// Version of the manifest layout (schemas/common.schema.json).
inline constexpr const char* kSchemaVersion = "1.0";

class StateReader;

/// Builds a state in `<parent>/.<name>.tmp-<pid>` and renames it to `out_dir` on commit().
/// If the writer is destroyed without commit() (an exception), the temporary directory is removed.
/// An existing state at `out_dir` is replaced atomically (renameat2 RENAME_EXCHANGE).
///
/// Fault injection for tests: if the environment variable SPECQUAD_FAULT_AFTER names an output
/// (e.g. "r"), the process kills itself with SIGKILL right after writing that output, as a crash
/// mid-write would.
class StateWriter {
 public:
  /// `stage` is the executable's name ("prep-features"); `out_dir` the final state directory.
  /// Throws IoError if the temporary directory cannot be created.
  StateWriter(std::filesystem::path out_dir, std::string stage);
  /// The same for a stage's run: takes over the stage's `timer` (its phases so far) and starts
  /// its "write state" phase, and records the command line and the parameters (after defaults).
  StateWriter(std::filesystem::path out_dir, std::string stage, const PhaseTimer& timer,
              std::string command, Json parameters);
  ~StateWriter();
  StateWriter(const StateWriter&) = delete;
  StateWriter& operator=(const StateWriter&) = delete;

  /// Records the command line (command_line(argc, argv) from stage_main.hpp).
  void set_command(std::string command) { command_ = std::move(command); }
  /// Parameters after defaults; mirror the stage's Options struct one to one.
  Json& parameters() { return parameters_; }
  /// The stage's own metrics (snake_case, unit in the name).
  Json& metrics() { return metrics_; }
  /// Phase timings; written to the manifest's "timings" object on commit().
  PhaseTimer& timer() { return timer_; }

  /// Records an input file (a mesh, a feature-edge file): its path as given and its SHA-256.
  void add_input_file(const std::string& name, const std::filesystem::path& file);
  /// Records an input state: its directory (relative to this state's final location), its stage,
  /// the SHA-256 of its manifest, and ("files") the SHA-256 of every output file it holds, so that
  /// verify_inputs() can name an upstream file that changed later.
  void add_input_state(const std::string& name, const StateReader& state);

  /// Writes NAME.npy and records it as an output.
  void write_array(const std::string& name, const NpyArray& a);
  /// Writes NAME.indptr.npy, NAME.indices.npy, NAME.data.npy and records them with the shape.
  void write_csr(const std::string& name, const SparseMatrix& m);
  /// Writes any other file (OBJ, JSON, PNG bytes) under `file_name`, recorded with its format.
  void write_file(const std::string& name, const std::string& file_name, const std::string& bytes,
                  const std::string& format);

  /// The directory being written (for libraries that write files themselves; record them with
  /// record_file()).
  const std::filesystem::path& temp_dir() const { return temp_dir_; }
  /// Records a file already written into temp_dir().
  void record_file(const std::string& name, const std::string& file_name,
                   const std::string& format);
  /// The final location.
  const std::filesystem::path& out_dir() const { return out_dir_; }

  /// Writes manifest.json (with timings and peak memory) and renames the state into place.
  /// Throws IoError on failure (the temporary directory is then removed).
  void commit();

 private:
  void record_output(Json entry);
  /// Throws std::invalid_argument if `name` or `file_name` is not a plain name or already used.
  void check_new_output(const std::string& name, const std::string& file_name) const;
  void maybe_fault(const std::string& name) const;

  std::filesystem::path out_dir_;
  std::filesystem::path temp_dir_;
  std::string stage_;
  std::string command_;
  Json parameters_ = Json::object();
  Json metrics_ = Json::object();
  Json inputs_ = Json::array();
  Json outputs_ = Json::array();
  PhaseTimer timer_;
  bool committed_ = false;
};

/// One file whose recorded hash no longer matches.
struct HashMismatch {
  std::string file;      ///< path of the file (as recorded)
  std::string expected;  ///< recorded SHA-256
  std::string actual;    ///< SHA-256 now ("missing" if the file is gone)
};

/// Opens a committed state. Every read re-hashes the file and compares with the manifest.
class StateReader {
 public:
  /// Throws InvalidInput if `dir` is not a state (no readable manifest.json).
  explicit StateReader(std::filesystem::path dir);

  const std::filesystem::path& dir() const { return dir_; }
  const Json& manifest() const { return manifest_; }
  std::string stage() const;
  const Json& parameters() const { return manifest_.at("parameters"); }
  const Json& metrics() const { return manifest_.at("metrics"); }
  /// SHA-256 of manifest.json as read.
  const std::string& manifest_sha256() const { return manifest_sha256_; }

  /// True if the state has an output called `name`.
  bool has_output(const std::string& name) const;
  /// Reads NAME.npy after checking its hash; throws InvalidInput naming the file if it changed.
  NpyArray read_array(const std::string& name) const;
  /// Reads a CSR matrix written by StateWriter::write_csr (hash-checked).
  SparseMatrix read_csr(const std::string& name) const;
  /// Reads any recorded output file's bytes (hash-checked).
  std::string read_file(const std::string& name) const;

  /// The input state recorded under `name` (e.g. "prep"), opened; nullopt if none was recorded.
  std::optional<StateReader> input_state(const std::string& name) const;
  /// Walks input states recursively and returns the first one whose stage is `stage`.
  std::optional<StateReader> find_upstream(const std::string& stage) const;

  /// Re-hashes every output; returns the mismatches (empty if the state is intact).
  std::vector<HashMismatch> verify_outputs() const;
  /// Re-hashes every recorded input file and input-state manifest; returns the mismatches.
  std::vector<HashMismatch> verify_inputs() const;

 private:
  const Json& output_entry(const std::string& name) const;
  std::vector<std::uint8_t> checked_bytes(const Json& entry) const;

  std::filesystem::path dir_;
  Json manifest_;
  std::string manifest_sha256_;
};

}  // namespace specquad::store
