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
#include <cstddef>
#include <deque>
#include <functional>
#include <initializer_list>
#include <memory>
#include <string>
#include <vector>

// CLI11 itself is included by core/cli.cpp and core/tool_main.cpp only: its
// header costs about 11 CPU s per translation unit at -O3, so the tools see
// the small foldkit API below instead (docs/design.md section 1).
namespace CLI {
class App;
class Option;
class Validator;
}  // namespace CLI

namespace foldkit::cli {

// A check of an option's value (Option::check), a CLI11 validator: the
// --help text and the error messages are CLI11's own.
class Check {
 public:
  explicit Check(std::shared_ptr<const CLI::Validator> validator);
  const CLI::Validator& validator() const { return *validator_; }

 private:
  std::shared_ptr<const CLI::Validator> validator_;
};
// Like CLI::Range: the value lies in [lo, hi] (--help shows "INT in [lo - hi]"
// or "FLOAT in [lo - hi]", hence one overload per type).
Check Range(int lo, int hi);
Check Range(double lo, double hi);
// Like CLI::IsMember: the value is one of `values`.
Check IsMember(std::initializer_list<std::string> values);
Check IsMember(std::initializer_list<int> values);
// Like CLI::Validator(check, description): `check` returns "" for a valid
// value, else the error message (it may also rewrite the value);
// `description` is shown by --help after the type (often "").
Check Custom(std::function<std::string(std::string&)> check, const std::string& description);
// Like CLI::PositiveNumber and CLI::NonNegativeNumber.
extern const Check PositiveNumber;
extern const Check NonNegativeNumber;

// One declared option or flag: the subset of CLI::Option the tools use, each
// method forwarding to CLI11's of the same name (and returning this, so that
// calls chain as in CLI11).
class Option {
 public:
  explicit Option(CLI::Option* option) : option_(option) {}
  Option* check(const Check& check);
  Option* capture_default_str();
  Option* required(bool value = true);
  Option* excludes(Option* other);
  Option* expected(int count);
  Option* expected(int min, int max);
  Option* allow_extra_args(bool value = true);
  Option* take_all();
  Option* delimiter(char separator);
  Option* type_name(const std::string& name);  // the type shown by --help, e.g. "N|band6"
  std::size_t count() const;                   // how many times the option was given
  std::string get_name() const;
  CLI::Option* cli11() const { return option_; }

 private:
  CLI::Option* option_;
};

// The parser a tool declares its arguments on (usage() below): a handle on
// the CLI::App that tool_main.cpp owns. Options stay valid while it lives.
class App {
 public:
  explicit App(CLI::App& app) : app_(&app) {}
  App(const App&) = delete;
  App& operator=(const App&) = delete;
  // Like CLI::App::add_option; T is one of the types instantiated in
  // core/cli.cpp (string, int, long, long long, unsigned, unsigned long,
  // double, vectors of string, int and double, a vector of string vectors).
  template <typename T>
  Option* add_option(const std::string& names, T& variable, const std::string& description = "");
  // Like CLI::App::add_flag, on a bool.
  Option* add_flag(const std::string& names, bool& flag, const std::string& description = "");
  CLI::App& cli11() { return *app_; }

 private:
  Option* wrap(CLI::Option* option);
  CLI::App* app_;
  std::deque<Option> options_;  // stable addresses
};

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
void usage(App& app);  // declare positional arguments and options
void run();            // the work; throw Error / UsageError on failure

// ---- provided by the framework ----
bool quiet();
bool force();
int threads();  // value of --threads (the OpenMP thread count is already set)
const std::string& tool_name();

// Declares an output file option (like app.add_option). After parsing and
// before run(), the framework checks every declared output that was given
// a value (check_output below), and refuses two outputs naming the same
// file; so nothing is computed for an output that cannot be written.
Option* add_output(App& app, const std::string& names, std::string& path,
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
Option* deprecate(Option* old_spelling, const std::string& current);

// A message on stderr prefixed by the tool name, unless --quiet.
void info(const std::string& message);
// "<tool>: warning: <message>" on stderr, unless --quiet (--quiet silences
// everything but errors, docs/design.md section 2.2).
void warn(const std::string& message);

}  // namespace foldkit::cli
