// main() of every tool; linked into tools only (not into libfoldkit.a).
#include <omp.h>
#include <sys/stat.h>

#include <iostream>

#include "cli.hpp"
#include "error.hpp"

namespace foldkit::cli {
namespace {
bool g_quiet = false, g_force = false;
int g_threads = 0;
std::string g_name = "foldkit";
}  // namespace

bool quiet() {
  return g_quiet;
}
bool force() {
  return g_force;
}
int threads() {
  return g_threads;
}
const std::string& tool_name() {
  return g_name;
}

void check_output(const std::string& path) {
  if (path.empty()) throw UsageError("empty output path");
  if (path == "-") return;
  struct stat st;
  if (::stat(path.c_str(), &st) == 0 && !g_force)
    throw UsageError("output '" + path + "' exists; use --force to overwrite it");
}

void info(const std::string& message) {
  if (!g_quiet) std::cerr << g_name << ": " << message << "\n";
}
void warn(const std::string& message) {
  std::cerr << g_name << ": warning: " << message << "\n";
}

}  // namespace foldkit::cli

int main(int argc, char** argv) {
  using namespace foldkit;
  const cli::ToolSpec s = cli::spec();
  cli::g_name = s.name;
  CLI::App app{s.summary + (s.description.empty() ? "" : "\n\n" + s.description), s.name};
  app.set_version_flag("--version", std::string(s.name) + " (foldkit) " + FOLDKIT_VERSION);
  app.add_flag("-q,--quiet", cli::g_quiet, "no progress or messages on stderr");
  app.add_flag("-f,--force", cli::g_force, "overwrite existing outputs");
  cli::g_threads = omp_get_max_threads();
  app.add_option("--threads", cli::g_threads, "number of threads (results do not depend on it)")
      ->check(CLI::Range(1, 1024))
      ->capture_default_str();
  try {
    cli::usage(app);
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    int rc = app.exit(e);
    return rc == 0 ? 0 : 2;
  } catch (const std::exception& e) {
    std::cerr << s.name << ": error: " << e.what() << "\n";
    return 2;
  }
  omp_set_num_threads(cli::g_threads);
  try {
    cli::run();
  } catch (const UsageError& e) {
    std::cerr << s.name << ": error: " << e.what() << "\n";
    std::cerr << "Run '" << s.name << " --help' for usage.\n";
    return 2;
  } catch (const Error& e) {
    std::cerr << s.name << ": error: " << e.what() << "\n";
    return 1;
  } catch (const std::bad_alloc&) {
    std::cerr << s.name << ": error: out of memory\n";
    return 1;
  } catch (const std::exception& e) {
    std::cerr << s.name << ": error: " << e.what() << "\n";
    return 1;
  }
  return 0;
}
