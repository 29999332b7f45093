// A stage killed mid-write (SPECQUAD_FAULT_AFTER) leaves no state, and the next run recovers.

#include <catch2/catch.hpp>

#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdlib>

#include "specquad/store/state.hpp"
#include "specquad/testing/testing.hpp"

using namespace specquad;
using namespace specquad::store;
namespace fs = std::filesystem;

namespace {

/// In a child process: writes arrays "a" and "b" into `out` with the fault set after `fault`,
/// then commits. Returns the child's wait status and pid.
std::pair<int, pid_t> run_child(const fs::path& out, const char* fault) {
  const pid_t pid = ::fork();
  if (pid == 0) {
    ::setenv("SPECQUAD_FAULT_AFTER", fault, 1);
    try {
      StateWriter w(out, "crash-test");
      w.write_array("a", vector_to_npy(std::vector<double>{1, 2}));
      w.write_array("b", vector_to_npy(std::vector<double>{3}));
      w.commit();
    } catch (...) {
      ::_exit(1);
    }
    ::_exit(0);
  }
  int status = 0;
  ::waitpid(pid, &status, 0);
  return {status, pid};
}

}  // namespace

TEST_CASE("a crash mid-write leaves no state; the next writer cleans up", "[state]") {
  testing::ScratchDir root("state-crash");
  const fs::path out = root / "prep";
  REQUIRE(::getenv("SPECQUAD_FAULT_AFTER") == nullptr);

  const auto [status, pid] = run_child(out, "b");
  REQUIRE(WIFSIGNALED(status));
  CHECK(WTERMSIG(status) == SIGKILL);
  CHECK(!fs::exists(out));
  const fs::path stale = root / (".prep.tmp-" + std::to_string(pid));
  REQUIRE(fs::exists(stale / "a.npy"));
  CHECK(fs::exists(stale / "b.npy"));
  CHECK(!fs::exists(stale / "manifest.json"));

  {
    StateWriter w(out, "crash-test");
    CHECK(!fs::exists(stale));
    w.write_array("a", vector_to_npy(std::vector<double>{1, 2}));
    w.commit();
  }
  CHECK(StateReader(out).verify_outputs().empty());
  std::vector<std::string> names;
  for (const auto& e : fs::directory_iterator(root.path()))
    names.push_back(e.path().filename().string());
  CHECK(names == std::vector<std::string>{"prep"});
}

TEST_CASE("a crash while replacing a state keeps the old one", "[state]") {
  testing::ScratchDir root("state-crash-replace");
  const fs::path out = root / "prep";
  const auto first = run_child(out, "none");
  REQUIRE(WIFEXITED(first.first));
  REQUIRE(WEXITSTATUS(first.first) == 0);
  const std::string manifest_before = StateReader(out).manifest_sha256();

  const auto second = run_child(out, "a");
  REQUIRE(WIFSIGNALED(second.first));
  const StateReader after(out);
  CHECK(after.manifest_sha256() == manifest_before);
  CHECK(after.verify_outputs().empty());
}

TEST_CASE("only temporaries of dead processes are removed", "[state]") {
  testing::ScratchDir root("state-stale-live");
  const pid_t dead = ::fork();
  if (dead == 0) ::_exit(0);
  ::waitpid(dead, nullptr, 0);
  const fs::path of_dead = root / (".prep.tmp-" + std::to_string(dead));
  const fs::path of_live = root / (".prep.tmp-" + std::to_string(::getppid()));  // our parent runs
  const fs::path other = root / ".other.tmp-1";
  for (const auto& d : {of_dead, of_live, other}) fs::create_directories(d);
  StateWriter w(root / "prep", "crash-test");
  CHECK(!fs::exists(of_dead));
  CHECK(fs::exists(of_live));
  CHECK(fs::exists(other));
}
