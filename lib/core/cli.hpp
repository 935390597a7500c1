// Command-line framework shared by every tool (MRtrix3 style).
//
// A tool is one file tools/<name>.cpp that defines the three functions below;
// main(), the standard options (--help --version --quiet --force --threads),
// overwrite protection of the declared outputs, error display and exit codes
// live in tool_main.cpp (docs/design.md section 2).
//
//   exit 0  success
//   exit 1  foldkit::Error (bad input, numerical failure)
//   exit 2  foldkit::UsageError or a command-line parse error, printed as
//           "<tool>: error: <message>" and "Run '<tool> --help' for usage."
#pragma once
#include <CLI/CLI.hpp>
#include <string>
#include <vector>

namespace foldkit::cli {

struct ToolSpec {
  std::string name;         // the command users type, e.g. "gi"
  std::string summary;      // one line
  std::string description;  // paragraphs shown by --help
  // The papers whose methods the tool implements, one citation each; --help
  // ends with them (docs/design.md section 7 has the full list).
  std::vector<std::string> references = {};
};

// Citations shared by several tools.
inline const char* const kTallinen2016 =
    "Tallinen T, Chung JY, Rousseau F, Girard N, Lefevre J, Mahadevan L. On the growth and "
    "form of cortical convolutions. Nature Physics 12, 588-593 (2016)";
inline const char* const kGermanaud2012 =
    "Germanaud D, Lefevre J, Toro R, Fischer C, Dubois J, Hertz-Pannier L, Mangin JF. Larger "
    "is twistier: spectral analysis of gyrification (SPANGY) applied to adult brain size "
    "polymorphism. NeuroImage 63, 1257-1272 (2012)";
inline const char* const kStudy =
    "On early brain folding patterns using biomechanical growth modeling (the study foldkit "
    "reproduces: BLL growth model, Hi = 0.74-5.96 mm, GI and SPANGY per week)";
inline const char* const kAllen1969 =
    "Allen HG. Analysis and Design of Structural Sandwich Panels. Pergamon, Oxford (1969): "
    "wrinkling of a stiff film on a compliant substrate";

// ---- defined by each tool ----
ToolSpec spec();
void usage(CLI::App& app);  // declare positional arguments and options
void run();                 // the work; throw Error / UsageError on failure

// ---- provided by the framework ----
bool quiet();
bool force();
int threads();  // value of --threads (the OpenMP thread count is already set)
const std::string& tool_name();

// Declares an output file option (like app.add_option). After parsing and
// before run(), the framework checks every declared output that was given
// a value (check_output below), and refuses two outputs naming the same
// file; so nothing is computed for an output that cannot be written.
CLI::Option* add_output(CLI::App& app, const std::string& names, std::string& path,
                        const std::string& description);

// Throws UsageError when `path` is an existing regular file and --force was
// not given, or when its directory does not exist or is not writable. "-"
// (stdout) and existing non-regular files (/dev/null, a FIFO) are always
// accepted. The framework calls it for declared outputs; call it by hand only
// for an output whose path is derived rather than given.
void check_output(const std::string& path);

// Marks `old_spelling` (declared by the tool on the same variable as the
// option `current`, e.g. "--tol" for "--rtol") as a deprecated spelling: it
// is hidden from --help and using it warns "<old> is deprecated; use
// <current>". Returns old_spelling.
CLI::Option* deprecate(CLI::Option* old_spelling, const std::string& current);

// A message on stderr prefixed by the tool name, unless --quiet.
void info(const std::string& message);
// "<tool>: warning: <message>" on stderr, unless --quiet (--quiet silences
// everything but errors, docs/design.md section 2.2).
void warn(const std::string& message);

}  // namespace foldkit::cli
