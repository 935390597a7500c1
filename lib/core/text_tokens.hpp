// Whitespace-separated tokens of text formats (.mesh, .off, legacy .vtk,
// ASCII arrays of .vtu and .gii), with line numbers for error messages, and
// the shortest round-trip formatting of doubles for writers.
#pragma once
#include <cstddef>
#include <cstdint>
#include <string>
#include <string_view>

namespace foldkit {

// Shortest decimal text that reads back to exactly `v` (std::to_chars).
std::string format_number(double v);
void append_number(std::string& out, double v);

class TextTokens {
 public:
  // `what` names the source in messages ("brain.mesh").
  explicit TextTokens(std::string_view text) : s_(text) {}

  // Next token (skipping spaces, tabs, CR, LF); empty at the end.
  std::string_view next();
  // Next token or throw Error "line L: unexpected end of file, expected <what>".
  std::string_view expect(const char* what);
  double next_double(const char* what);  // accepts nan/inf text (callers check)
  long long next_integer(const char* what);
  // Skips to the start of the next line.
  void skip_line();
  // The rest of the current line (without CR/LF), advancing past it.
  std::string_view rest_of_line();
  bool at_end();
  // 1-based line number of the last token returned (for messages).
  std::size_t line() const { return line_; }
  std::size_t offset() const { return pos_; }
  void set_offset(std::size_t p);
  // Skips '#' comments to end of line as whitespace when enabled.
  void set_comment_char(char c) { comment_ = c; }

 private:
  void skip_space();
  std::string_view s_;
  std::size_t pos_ = 0;
  std::size_t line_ = 1, cur_line_ = 1;
  char comment_ = 0;
};

// Parses a whole token as a number; false on junk.
bool parse_double(std::string_view tok, double& v);
bool parse_integer(std::string_view tok, long long& v);

}  // namespace foldkit
