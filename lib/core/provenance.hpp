// Provenance of the files the tools write (docs/design.md section 3.1):
// every JSON result, CSV table and state records the foldkit version it was
// built from and the command line that produced it, so a result found later
// says how to make it again.
//
// The version is baked in at build time (FOLDKIT_VERSION, from `git describe
// --always --dirty`; the Makefile's fallback when not built from git). The
// command line is set once by the tool framework (tool_main.cpp) before
// parsing; library code and unit tests that never set it get "".
#pragma once
#include <string>
#include <vector>

namespace foldkit {

const std::string& foldkit_version();
const std::string& command_line();
// Records argv[0..argc) (argv[0] as typed) as the command line, shell-quoted.
void set_command_line(int argc, const char* const* argv);

// The words joined by single spaces, each quoted for a POSIX shell only when
// it needs it, so the line can be pasted back into a shell:
// {"gi", "a b.vtu", "-o", "it's.json"} -> "gi 'a b.vtu' -o 'it'\''s.json'".
std::string shell_join(const std::vector<std::string>& words);

// The JSON object text `object` (e.g. nlohmann's dump(2) output, any
// indentation, trailing newline kept) with one more last member
//   "foldkit": {"version": "...", "command_line": "..."}
// Throws std::invalid_argument when `object` is not an object's text.
std::string json_with_provenance(const std::string& object);

// The header comment of every CSV a tool writes, before the column names:
//   "# foldkit <version>\n# command: <command line>\n"
// (readers skip lines starting with '#': gnuplot, volume-fit --csv, pandas
// with comment='#'). A newline inside the command line is written as "\n".
std::string csv_provenance_comment();

}  // namespace foldkit
