#include "specquad/core/stage_main.hpp"

#include <dlfcn.h>
#include <unistd.h>

#include <cstdio>
#include <cstdlib>
#include <exception>
#include <fstream>
#include <string>
#include <vector>

#include "specquad/core/errors.hpp"
#include "specquad/core/log.hpp"

namespace specquad {
namespace {
// Huge pages, and a heap that keeps what it has for reuse: no trimming below 1 GiB, 64 MiB of
// padding per heap extension, and blocks up to 32 MiB from the heap instead of a fresh mapping.
// With huge pages every page handed back and touched again is 2 MiB zeroed anew by the kernel;
// keeping them made the stages 5-20% faster (docs/DESIGN.md "Huge pages").
constexpr const char* kHugePageTunable =
    "glibc.malloc.hugetlb=1:glibc.malloc.trim_threshold=1073741824:"
    "glibc.malloc.top_pad=67108864:glibc.malloc.mmap_threshold=33554432";
bool g_quiet = false;
bool g_verbose = false;

std::string shell_quote(const std::string& s) {
  if (!s.empty() && s.find_first_not_of("abcdefghijklmnopqrstuvwxyzABCDEFGHIJKLMNOPQRSTUVWXYZ"
                                        "0123456789_-+=/.,:@%") == std::string::npos)
    return s;
  std::string out = "'";
  for (char c : s) out += (c == '\'') ? std::string("'\\''") : std::string(1, c);
  return out + "'";
}
/// OpenBLAS (CHOLMOD's BLAS on Debian) runs one thread unless OPENBLAS_NUM_THREADS says
/// otherwise: its spinning threads slowed factorisations 10-20x on a loaded 2-core machine (a
/// batch of stages, a cluster node shared with others), and its thread count enters the rounding,
/// so one thread also makes output bytes independent of the machine. Looked up at run time, so
/// another BLAS behind libblas.so.3 is left alone.
void configure_blas_threads() {
  if (std::getenv("OPENBLAS_NUM_THREADS")) return;
  using SetThreads = void (*)(int);
  if (auto set = reinterpret_cast<SetThreads>(dlsym(RTLD_DEFAULT, "openblas_set_num_threads")))
    set(1);
}

/// True if the kernel backs memory with transparent huge pages only where a program asks for
/// them (the "[madvise]" setting, Debian's default), i.e. if asking would change anything.
bool huge_pages_on_request() {
  std::ifstream in("/sys/kernel/mm/transparent_hugepage/enabled");
  std::string mode;
  std::getline(in, mode);
  return mode.find("[madvise]") != std::string::npos;
}

/// CLI11 checks required options before it complains about unknown ones, so "solve-qe --bogus"
/// would say "--in is required": an argument nothing took is named first.
std::string parse_error_message(CLI::App& app, const CLI::ParseError& e) {
  const std::vector<std::string> extras = app.remaining(true);
  if (extras.empty() || dynamic_cast<const CLI::ExtrasError*>(&e)) return e.what();
  return CLI::ExtrasError(extras).what();
}

}  // namespace

// Every stage first-touches tens to hundreds of MiB (CHOLMOD's factor, the stencil matrices); with
// 4 KiB pages that is one page fault per 4 KiB, and in a virtual machine the faults took a third of
// the time (fandisk's pipeline 9.2 s -> 6.2 s of stage time with huge pages; docs/DESIGN.md "Huge
// pages"). The tunable can only be read by glibc at start-up, hence the exec. If the exec fails the
// program simply goes on with 4 KiB pages; the variable stays set, so nothing loops.
// With one_blas_thread the restarted program also has OPENBLAS_NUM_THREADS=1 unless it was set:
// the one thread configure_blas_threads would choose anyway, but decided before OpenBLAS loads, so
// that it starts no worker thread (which otherwise spins for about 0.1 s of a core at start-up,
// a third of subdivide's CPU time on fandisk).
void restart_with_huge_pages(char** argv, bool one_blas_thread) {
  if (std::getenv("GLIBC_TUNABLES") || !huge_pages_on_request()) return;
  if (setenv("GLIBC_TUNABLES", kHugePageTunable, 0) != 0) return;
  const bool set_blas = one_blas_thread && !std::getenv("OPENBLAS_NUM_THREADS") &&
                        setenv("OPENBLAS_NUM_THREADS", "1", 0) == 0;
  execv("/proc/self/exe", argv);
  // Still here: the exec failed. OpenBLAS is loaded with its default threads already, so the
  // variable must go again for configure_blas_threads to set one thread.
  if (set_blas) unsetenv("OPENBLAS_NUM_THREADS");
}

void add_common_options(CLI::App& app) {
  app.add_flag("-q,--quiet", g_quiet, "Print only warnings and errors");
  app.add_flag("-v,--verbose", g_verbose, "Print detail lines as well as phases");
  app.set_version_flag("--version", std::string(SPECQUAD_VERSION));
}

std::optional<int> parse_command_line(CLI::App& app, int argc, char** argv) {
  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForAllHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForVersion& e) {
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    std::fprintf(stderr, "%s: error: %s (see --help)\n", app.get_name().c_str(),
                 parse_error_message(app, e).c_str());
    return kExitBadInput;
  }
  set_verbosity(g_quiet ? Verbosity::Quiet : (g_verbose ? Verbosity::Verbose : Verbosity::Normal));
  return std::nullopt;
}

int run_reporting_errors(const std::string& program, const std::function<void()>& body) {
  try {
    body();
    return kExitOk;
  } catch (const std::bad_alloc&) {
    std::fprintf(stderr, "%s: error: out of memory\n", program.c_str());
    return kExitNumerical;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "%s: error: %s\n", program.c_str(), e.what());
    return exit_code_for(e);
  }
}

int stage_main(CLI::App& app, int argc, char** argv, const std::function<void()>& body) {
  restart_with_huge_pages(argv, true);
  if (const std::optional<int> status = parse_command_line(app, argc, argv)) return *status;
  if (const char* tunables = std::getenv("GLIBC_TUNABLES");
      tunables && std::string(tunables) == kHugePageTunable)
    log_detail(app.get_name() +
               ": malloc on transparent huge pages (GLIBC_TUNABLES=" + std::string(tunables) + ")");
  configure_blas_threads();
  return run_reporting_errors(app.get_name(), body);
}

std::string command_line(int argc, char** argv) {
  std::string out;
  for (int i = 0; i < argc; ++i) {
    if (i) out += ' ';
    out += shell_quote(argv[i]);
  }
  return out;
}

}  // namespace specquad
