#include "core/provenance.hpp"

#include <cstdio>
#include <stdexcept>
#include <string_view>

#ifndef FOLDKIT_VERSION
#define FOLDKIT_VERSION "unknown"
#endif

namespace foldkit {

namespace {
std::string g_command_line;

bool plain_word(const std::string& w) {
  if (w.empty()) return false;
  for (char c : w) {
    const bool ok = (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') ||
                    std::string_view("_-./=:,+@%^").find(c) != std::string_view::npos;
    if (!ok) return false;
  }
  return true;
}

// JSON string literal of s (RFC 8259: quote, backslash and control
// characters escaped; other bytes copied, so UTF-8 passes through).
std::string json_string(const std::string& s) {
  std::string o = "\"";
  for (unsigned char c : s) {
    if (c == '"' || c == '\\') {
      o += '\\';
      o += static_cast<char>(c);
    } else if (c == '\n') {
      o += "\\n";
    } else if (c == '\t') {
      o += "\\t";
    } else if (c < 0x20) {
      char b[8];
      std::snprintf(b, sizeof b, "\\u%04x", c);
      o += b;
    } else {
      o += static_cast<char>(c);
    }
  }
  return o + "\"";
}
}  // namespace

const std::string& foldkit_version() {
  static const std::string v = FOLDKIT_VERSION;
  return v;
}

const std::string& command_line() {
  return g_command_line;
}

void set_command_line(int argc, const char* const* argv) {
  std::vector<std::string> words(argv, argv + argc);
  g_command_line = shell_join(words);
}

std::string shell_join(const std::vector<std::string>& words) {
  std::string out;
  for (const std::string& w : words) {
    if (!out.empty()) out += ' ';
    if (plain_word(w)) {
      out += w;
      continue;
    }
    out += '\'';
    for (char c : w) out += c == '\'' ? std::string("'\\''") : std::string(1, c);
    out += '\'';
  }
  return out;
}

std::string json_with_provenance(const std::string& object) {
  const std::size_t close = object.find_last_not_of(" \t\r\n");
  const std::size_t open = object.find_first_not_of(" \t\r\n");
  if (close == std::string::npos || object[close] != '}' || object[open] != '{')
    throw std::invalid_argument("json_with_provenance: not a JSON object");
  // The indentation of the existing members (dump(2): two spaces), or one
  // line when the object is written on one line.
  const std::size_t nl = object.find('\n', open);
  const bool pretty = nl != std::string::npos && nl < close;
  std::string indent, inner;
  if (pretty) {
    const std::size_t first = object.find_first_not_of(" \t", nl + 1);
    indent = object.substr(nl + 1, first - nl - 1);
    inner = indent + indent;
  }
  const std::string sep = pretty ? "\n" : " ";
  const std::string member = json_string("foldkit") + ": {" + sep + inner + json_string("version") +
                             ": " + json_string(foldkit_version()) + "," + sep + inner +
                             json_string("command_line") + ": " + json_string(command_line()) +
                             sep + indent + "}";
  // Is the object empty? Then no comma before the new member.
  const std::size_t last = object.find_last_not_of(" \t\r\n", close - 1);
  const bool empty = last == open;
  std::string out = object.substr(0, last + 1);
  out += empty ? "" : ",";
  out += sep + indent + member + (pretty ? "\n" : " ");
  out += object.substr(close);
  return out;
}

std::string csv_provenance_comment() {
  std::string cmd;
  for (char c : command_line()) cmd += c == '\n' ? std::string("\\n") : std::string(1, c);
  return "# foldkit " + foldkit_version() + "\n# command: " + cmd + "\n";
}

}  // namespace foldkit
