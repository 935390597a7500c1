// main() of every tool; linked into tools only (not into libfoldkit.a).
#include <omp.h>

#include <sys/stat.h>
#include <unistd.h>

#include <cmath>
#include <csignal>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <iostream>
#include <map>
#include <tuple>

#include <CLI/CLI.hpp>

#include "core/cli.hpp"
#include "core/error.hpp"
#include "core/provenance.hpp"

namespace foldkit::cli {
namespace {
bool g_quiet = false, g_force = false;
int g_threads = 0;
std::string g_name = "foldkit";
// Declared outputs: option name and the string the parser fills.
std::vector<std::pair<std::string, std::string*>> g_outputs;
// Deprecated spellings: the option, its spelling and the name to use instead.
std::vector<std::tuple<const CLI::Option*, std::string, std::string>> g_deprecated;

void check_declared_outputs() {
  std::map<std::string, std::string> seen;  // canonical path -> option
  for (const auto& [name, path] : g_outputs) {
    if (path->empty()) continue;
    check_output(*path);
    if (*path == "-") {
      if (seen.count("-"))
        throw UsageError(name + " and " + seen["-"] + " both write to stdout ('-')");
      seen["-"] = name;
      continue;
    }
    std::error_code ec;
    const std::string key =
        std::filesystem::weakly_canonical(std::filesystem::absolute(*path), ec).string();
    if (ec) continue;
    struct stat st;
    const bool special = ::stat(path->c_str(), &st) == 0 && !S_ISREG(st.st_mode);
    if (!special && seen.count(key))
      throw UsageError(name + " and " + seen[key] + " name the same file '" + *path + "'");
    seen[key] = name;
  }
}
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

Option* add_output(App& app, const std::string& names, std::string& path,
                   const std::string& description) {
  Option* o = app.add_option(names, path, description);
  g_outputs.emplace_back(o->get_name(), &path);
  return o;
}

Option* deprecate(Option* old_spelling, const std::string& current) {
  // The name first: CLI11 gives hidden options (group "") an empty name.
  g_deprecated.emplace_back(old_spelling->cli11(), old_spelling->get_name(), current);
  old_spelling->cli11()->group("");  // not listed by --help
  return old_spelling;
}

void check_output(const std::string& path) {
  if (path.empty()) throw UsageError("empty output path");
  if (path == "-") return;
  struct stat st;
  if (::stat(path.c_str(), &st) == 0) {
    if (!S_ISREG(st.st_mode)) {
      if (S_ISDIR(st.st_mode)) throw UsageError("output '" + path + "' is a directory");
      return;  // /dev/null, a FIFO, a terminal: written through, never replaced
    }
    if (!g_force) throw UsageError("output '" + path + "' exists; use --force to overwrite it");
  }
  // Outputs are written as a temporary file in the same directory and
  // renamed, so the directory itself must exist and be writable.
  std::string dir = std::filesystem::path(path).parent_path().string();
  if (dir.empty()) dir = ".";
  if (::stat(dir.c_str(), &st) != 0 || !S_ISDIR(st.st_mode))
    throw UsageError("output '" + path + "': directory '" + dir + "' does not exist");
  if (::access(dir.c_str(), W_OK) != 0)
    throw UsageError("output '" + path + "': directory '" + dir + "' is not writable");
}

void info(const std::string& message) {
  if (!g_quiet) std::cerr << g_name << ": " << message << "\n";
}
void warn(const std::string& message) {
  if (!g_quiet) std::cerr << g_name << ": warning: " << message << "\n";
}

}  // namespace foldkit::cli

int main(int argc, char** argv) {
  using namespace foldkit;
  // Two settings that are read before main(), hence one re-execution with
  // both set (only when one is missing; if exec fails the tool runs on with
  // the defaults; docs/design.md section 8.1):
  // - threads that wait for a barrier sleep instead of spinning, unless the
  //   user chose: on a shared machine libgomp's default spinning made 2
  //   threads 5-10 times slower than 1 (OMP_WAIT_POLICY, read by libgomp);
  // - malloc asks for transparent huge pages for its large blocks
  //   (GLIBC_TUNABLES glibc.malloc.hugetlb=1, glibc 2.35 and later; appended
  //   to the user's tunables, never replacing one they set): the first
  //   touch of grow's per-tet arrays and file buffers took a third of a
  //   short segment's process time in 4 KiB page faults.
  // The binary's own path, not /proc/self/exe: the kernel names a process
  // after the file it executes, and "exe" in ps, top and /proc/PID/comm
  // would hide which tool runs.
  bool reexec = false;
  if (std::getenv("OMP_WAIT_POLICY") == nullptr && setenv("OMP_WAIT_POLICY", "passive", 1) == 0)
    reexec = true;
  const char* tunables = std::getenv("GLIBC_TUNABLES");
  if (tunables == nullptr || std::strstr(tunables, "glibc.malloc.hugetlb") == nullptr) {
    const std::string t = (tunables && *tunables ? std::string(tunables) + ":" : std::string()) +
                          "glibc.malloc.hugetlb=1";
    if (setenv("GLIBC_TUNABLES", t.c_str(), 1) == 0) reexec = true;
  }
  if (reexec) {
    char self[4096];
    const ssize_t n = readlink("/proc/self/exe", self, sizeof self - 1);
    if (n > 0) {
      self[n] = '\0';
      execv(self, argv);
    }
  }
  // A write beyond the file-size limit (ulimit -f) then fails with EFBIG,
  // which the writers report as an error naming the file, instead of
  // SIGXFSZ killing the tool with a core dump and no message.
  std::signal(SIGXFSZ, SIG_IGN);
  const cli::ToolSpec s = cli::spec();
  cli::g_name = s.name;
  set_command_line(argc, argv);
  // Exit 2 with one format for every usage error, whether CLI11 or the tool
  // found it (docs/design.md section 2.2).
  const auto usage_error = [&](const std::string& message) {
    std::cerr << s.name << ": error: " << message << "\n"
              << "Run '" << s.name << " --help' for usage.\n";
    return 2;
  };
  CLI::App app{s.summary + (s.description.empty() ? "" : "\n\n" + s.description), s.name};
  if (!s.references.empty()) {
    std::string refs = "\nReferences:\n";
    for (const auto& r : s.references) refs += "  " + r + "\n";
    app.footer(refs);
  }
  app.set_version_flag("--version", std::string(s.name) + " (foldkit) " + foldkit_version());
  app.add_flag("-q,--quiet", cli::g_quiet, "no progress or messages on stderr");
  app.add_flag("-f,--force", cli::g_force, "overwrite existing outputs");
  cli::g_threads = omp_get_max_threads();
  app.add_option("--threads", cli::g_threads, "number of threads (results do not depend on it)")
      ->check(CLI::Range(1, 1024))
      ->capture_default_str();
  // The tool declares its options through the foldkit API (core/cli.hpp);
  // `tool_app` keeps them alive until run() has finished.
  cli::App tool_app(app);
  try {
    cli::usage(tool_app);
    // Every floating-point option refuses NaN and infinity at parse time
    // (CLI11's range checks let NaN through: every comparison is false).
    const CLI::Validator finite(
        [](std::string& text) -> std::string {
          char* end = nullptr;
          const double v = std::strtod(text.c_str(), &end);
          if (end == text.c_str() || *end != '\0') return "must be a number, got '" + text + "'";
          if (!std::isfinite(v)) return "must be a finite number, got " + text;
          return {};
        },
        "");
    // Integer options: a number first, so "abc" is not reported as out of range.
    const CLI::Validator integer(
        [](std::string& text) -> std::string {
          char* end = nullptr;
          (void)std::strtoll(text.c_str(), &end, 10);
          if (end == text.c_str() || *end != '\0') return "must be an integer, got '" + text + "'";
          return {};
        },
        "");
    for (CLI::Option* o : app.get_options()) {
      // transform() puts the check first, ahead of the tool's range checks.
      const std::string type = o->get_type_name();
      if (type.find("FLOAT") != std::string::npos)
        o->transform(finite);
      else if (type.rfind("INT", 0) == 0 || type.rfind("UINT", 0) == 0)
        o->transform(integer);
    }
    app.parse(argc, argv);
    for (const auto& [old_spelling, old_name, current] : cli::g_deprecated)
      if (old_spelling->count() > 0) cli::warn(old_name + " is deprecated; use " + current);
    cli::check_declared_outputs();
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForAllHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForVersion& e) {
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    // A hidden (deprecated) spelling has no name in CLI11's messages
    // (": Value ..."): put back the spelling the user typed.
    std::string message = e.what();
    if (message.rfind(": ", 0) == 0)
      for (const auto& [old_spelling, old_name, current] : cli::g_deprecated)
        if (old_spelling->count() > 0) {
          message = old_name + message;
          break;
        }
    return usage_error(message);
  } catch (const std::exception& e) {
    return usage_error(e.what());
  }
  omp_set_num_threads(cli::g_threads);
  try {
    cli::run();
  } catch (const UsageError& e) {
    return usage_error(e.what());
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
