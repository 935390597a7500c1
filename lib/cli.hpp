// Command-line framework shared by every tool (MRtrix3 style).
//
// A tool is one file tools/<name>.cpp that defines the three functions below;
// main(), the standard options (--help --version --quiet --force --threads),
// overwrite protection, error display and exit codes live in tool_main.cpp.
//
//   exit 0  success
//   exit 1  foldkit::Error (bad input, numerical failure)
//   exit 2  foldkit::UsageError or a command-line parse error
#pragma once
#include <CLI/CLI.hpp>
#include <string>

namespace foldkit::cli {

struct ToolSpec {
  std::string name;         // the command users type, e.g. "gi"
  std::string summary;      // one line
  std::string description;  // paragraphs shown by --help
};

// ---- defined by each tool ----
ToolSpec spec();
void usage(CLI::App& app);  // declare positional arguments and options
void run();                 // the work; throw Error / UsageError on failure

// ---- provided by the framework ----
bool quiet();
bool force();
int threads();  // value of --threads (the OpenMP thread count is already set)
const std::string& tool_name();

// Throws UsageError when `path` exists and --force was not given ("-" is
// always allowed). Call before doing the work, so nothing is computed for an
// output that cannot be written.
void check_output(const std::string& path);

// A message on stderr prefixed by the tool name, unless --quiet.
void info(const std::string& message);
// A warning on stderr (shown even with --quiet).
void warn(const std::string& message);

}  // namespace foldkit::cli
