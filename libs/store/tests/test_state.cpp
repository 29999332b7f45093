// StateWriter/StateReader: atomic commit, replacement, manifests, stale-file detection.

#include <catch2/catch.hpp>

#include <fstream>

#include "specquad/store/sha256.hpp"
#include "specquad/store/state.hpp"
#include "specquad/testing/testing.hpp"

using namespace specquad;
using namespace specquad::store;
namespace fs = std::filesystem;

namespace {

NpyArray density(int n) {
  std::vector<double> r(n);
  for (int i = 0; i < n; ++i) r[i] = 1.0 + 0.5 * i;
  return vector_to_npy(r);
}

/// Names in `dir`, sorted.
std::vector<std::string> listing(const fs::path& dir) {
  std::vector<std::string> names;
  for (const auto& e : fs::directory_iterator(dir)) names.push_back(e.path().filename().string());
  std::sort(names.begin(), names.end());
  return names;
}

/// Flips one byte at `offset` of `file`.
void corrupt(const fs::path& file, std::streamoff offset) {
  std::fstream f(file, std::ios::in | std::ios::out | std::ios::binary);
  f.seekg(offset);
  const char c = static_cast<char>(f.get());
  f.seekp(offset);
  f.put(static_cast<char>(c ^ 0x01));
}

void write_prep(const fs::path& out, int n) {
  StateWriter w(out, "prep-features");
  w.parameters()["quads"] = 3000;
  w.metrics()["vertex_count"] = n;
  w.timer().start("load");
  w.write_array("r", density(n));
  w.timer().start("save");
  Eigen::MatrixXi F(1, 3);
  F << 0, 1, 2;
  w.write_array("F", matrix_to_npy<std::int32_t>(F));
  w.commit();
}

}  // namespace

TEST_CASE("commit creates the state with manifest and hashed outputs", "[state]") {
  testing::ScratchDir root("state-commit");
  const fs::path out = root / "model/prep";  // the parent does not exist yet
  write_prep(out, 4);
  CHECK(listing(root / "model") == std::vector<std::string>{"prep"});
  CHECK(listing(out) == std::vector<std::string>{"F.npy", "manifest.json", "r.npy"});

  std::ifstream in(out / "manifest.json");
  const Json m = Json::parse(in);
  std::vector<std::string> keys;
  for (const auto& [k, v] : m.items()) keys.push_back(k);
  CHECK(keys == std::vector<std::string>{"schema_version", "stage", "tool_version", "command",
                                         "parameters", "inputs", "outputs", "timings",
                                         "peak_memory_bytes", "metrics"});
  CHECK(m["stage"] == "prep-features");
  CHECK(m["tool_version"] == SPECQUAD_VERSION);
  CHECK(m["parameters"]["quads"] == 3000);
  CHECK(m["metrics"]["vertex_count"] == 4);
  CHECK(m["peak_memory_bytes"].get<std::int64_t>() > 0);
  std::vector<std::string> phases;
  for (const auto& [k, v] : m["timings"].items()) phases.push_back(k);
  CHECK(phases == std::vector<std::string>{"load", "save", "total"});
  REQUIRE(m["outputs"].size() == 2);
  const Json& r = m["outputs"][0];
  CHECK(r["name"] == "r");
  CHECK(r["file"] == "r.npy");
  CHECK(r["format"] == "npy");
  CHECK(r["dtype"] == "float64");
  CHECK(r["shape"] == Json::array({4}));
  CHECK(r["sha256"] == sha256_file(out / "r.npy"));
  CHECK(m["outputs"][1]["dtype"] == "int32");
  CHECK(m["outputs"][1]["shape"] == Json::array({1, 3}));

  const StateReader reader(out);
  CHECK(reader.stage() == "prep-features");
  CHECK(reader.manifest_sha256() == sha256_file(out / "manifest.json"));
  CHECK(reader.read_array("r").data == density(4).data);
  CHECK(reader.verify_outputs().empty());
  CHECK(reader.has_output("F"));
  CHECK(!reader.has_output("V"));
  CHECK_THROWS_AS(reader.read_array("V"), InvalidInput);
}

TEST_CASE("a writer destroyed without commit leaves nothing", "[state]") {
  testing::ScratchDir root("state-abort");
  {
    StateWriter w(root / "qe", "solve-qe");
    w.write_array("f", density(3));
    CHECK(fs::exists(w.temp_dir() / "f.npy"));
    CHECK(w.temp_dir().parent_path() == fs::absolute(root.path()));
  }
  CHECK(listing(root.path()).empty());
}

TEST_CASE("commit replaces an existing state", "[state]") {
  testing::ScratchDir root("state-replace");
  const fs::path out = root / "prep";
  write_prep(out, 4);
  {
    StateWriter w(root / "prep/", "prep-features");  // trailing separator is fine
    w.write_array("V", density(6));
    w.commit();
  }
  CHECK(listing(root.path()) == std::vector<std::string>{"prep"});
  CHECK(listing(out) == std::vector<std::string>{"V.npy", "manifest.json"});
  CHECK(StateReader(out).read_array("V").shape == std::vector<std::int64_t>{6});
}

TEST_CASE("a writer refuses to replace a directory that is not a state", "[state]") {
  testing::ScratchDir root("state-refuse");
  fs::create_directories(root / "home");
  testing::write_text(root / "home/precious.txt", "keep me");
  CHECK_THROWS_AS(StateWriter(root / "home", "prep-features"), InvalidInput);
  testing::write_text(root / "file", "x");
  CHECK_THROWS_AS(StateWriter(root / "file", "prep-features"), InvalidInput);
  CHECK(fs::exists(root / "home/precious.txt"));
}

TEST_CASE("csr matrices and other files round trip through a state", "[state]") {
  testing::ScratchDir root("state-csr");
  SparseMatrix L(3, 4);
  L.insert(0, 0) = 2;
  L.insert(2, 3) = -1;
  {
    StateWriter w(root / "ops", "build-operators");
    w.write_csr("L", L);
    w.write_file("report", "report.json", "{}\n", "json");
    CHECK_THROWS_AS(w.write_array("L.data", density(1)), std::invalid_argument);
    w.commit();
  }
  const StateReader ops(root / "ops");
  CHECK(Eigen::MatrixXd(ops.read_csr("L")) == Eigen::MatrixXd(L));
  CHECK(ops.read_file("report") == "{}\n");
  const Json& indptr = ops.manifest()["outputs"][0];
  CHECK(indptr["name"] == "L.indptr");
  CHECK(indptr["file"] == "L.indptr.npy");
  CHECK(indptr["csr"]["matrix"] == "L");
  CHECK(indptr["csr"]["shape"] == Json::array({3, 4}));
  CHECK(indptr["csr"]["nnz"] == 2);
  CHECK(ops.manifest()["outputs"][3]["format"] == "json");
}

TEST_CASE("a changed file is refused with its name and reported by verify", "[state]") {
  testing::ScratchDir root("state-stale");
  const fs::path out = root / "prep";
  write_prep(out, 4);
  corrupt(out / "r.npy", 128 + 3);  // a byte of the data, not the header
  const StateReader reader(out);
  try {
    reader.read_array("r");
    FAIL("no exception");
  } catch (const InvalidInput& e) {
    const std::string msg = e.what();
    CHECK_THAT(msg, Catch::Contains((out / "r.npy").string()));
    CHECK_THAT(msg, Catch::Contains("changed since the state was written"));
  }
  CHECK_NOTHROW(reader.read_array("F"));
  const auto mismatches = reader.verify_outputs();
  REQUIRE(mismatches.size() == 1);
  CHECK(mismatches[0].file == (out / "r.npy").string());
  CHECK(mismatches[0].actual == sha256_file(out / "r.npy"));
  fs::remove(out / "F.npy");
  CHECK(reader.verify_outputs().size() == 2);
  CHECK(reader.verify_outputs()[1].actual == "missing");
}

TEST_CASE("not a state: no manifest, bad JSON, missing keys", "[state]") {
  testing::ScratchDir root("state-bad");
  CHECK_THROWS_WITH(StateReader(root.path()), Catch::Contains("not a state (no manifest.json)"));
  testing::write_text(root / "manifest.json", "{\"stage\": ");
  CHECK_THROWS_WITH(StateReader(root.path()), Catch::Contains("not valid JSON"));
  testing::write_text(root / "manifest.json", "{\"stage\": \"x\"}");
  CHECK_THROWS_WITH(StateReader(root.path()), Catch::Contains("missing key 'parameters'"));
}

TEST_CASE("input states are recorded relative, resolved, walked and verified", "[state]") {
  testing::ScratchDir root("state-chain");
  testing::write_text(root / "mesh.off", "OFF\n");
  write_prep(root / "prep", 4);
  {
    StateWriter w(root / "ops", "build-operators");
    const StateReader prep(root / "prep");
    w.add_input_state("prep", prep);
    w.add_input_file("mesh", root / "mesh.off");
    w.write_array("M", density(4));
    w.commit();
  }
  {
    StateWriter w(root / "qe", "solve-qe");
    w.add_input_state("ops", StateReader(root / "ops"));
    w.write_array("f", density(4));
    w.commit();
  }
  const StateReader qe(root / "qe");
  const Json& in = qe.manifest()["inputs"][0];
  CHECK(in["kind"] == "state");
  CHECK(in["path"] == "../ops");
  CHECK(in["stage"] == "build-operators");
  CHECK(in["sha256"] == sha256_file(root / "ops/manifest.json"));
  CHECK(in["files"]["M.npy"] == sha256_file(root / "ops/M.npy"));
  const auto prep = qe.find_upstream("prep-features");
  REQUIRE(prep.has_value());
  CHECK(prep->read_array("r").shape == std::vector<std::int64_t>{4});
  CHECK(!qe.find_upstream("subdivide").has_value());
  CHECK(!qe.input_state("prep").has_value());
  const StateReader ops = *qe.input_state("ops");
  CHECK(ops.verify_inputs().empty());

  corrupt(root / "prep/r.npy", 130);
  fs::remove(root / "mesh.off");
  const auto mismatches = ops.verify_inputs();
  REQUIRE(mismatches.size() == 2);
  CHECK_THAT(mismatches[0].file, Catch::Contains("prep/r.npy"));
  CHECK(mismatches[1].actual == "missing");

  write_prep(root / "prep", 5);  // rerun upstream: ops is now stale
  CHECK_THROWS_WITH(ops.input_state("prep"), Catch::Contains("changed since"));
}
