#include "core/text_tokens.hpp"

#include <charconv>
#include <cmath>
#include <limits>

#include "core/error.hpp"

namespace foldkit {

void append_number(std::string& out, double v) {
  char buf[32];
  auto r = std::to_chars(buf, buf + sizeof buf, v);
  out.append(buf, r.ptr);
}

std::string format_number(double v) {
  std::string s;
  append_number(s, v);
  return s;
}

bool parse_double(std::string_view t, double& v) {
  if (t.empty()) return false;
  std::size_t b = (t[0] == '+') ? 1 : 0;
  auto r = std::from_chars(t.data() + b, t.data() + t.size(), v);
  if (r.ec == std::errc::result_out_of_range) {
    // Denormal or overflow: strtod gives the conventional answer.
    v = std::strtod(std::string(t).c_str(), nullptr);
    return true;
  }
  if (r.ec != std::errc() || r.ptr != t.data() + t.size()) {
    // Fortran-style exponents (1.0D+01) appear in old mesh files.
    std::string s(t);
    for (char& c : s)
      if (c == 'd' || c == 'D') c = 'e';
    char* end = nullptr;
    v = std::strtod(s.c_str(), &end);
    return end == s.c_str() + s.size() && !s.empty();
  }
  return true;
}

bool parse_integer(std::string_view t, long long& v) {
  if (t.empty()) return false;
  std::size_t b = (t[0] == '+') ? 1 : 0;
  auto r = std::from_chars(t.data() + b, t.data() + t.size(), v);
  return r.ec == std::errc() && r.ptr == t.data() + t.size();
}

void TextTokens::skip_space() {
  while (pos_ < s_.size()) {
    char c = s_[pos_];
    if (c == '\n') {
      ++cur_line_;
      ++pos_;
    } else if (c == ' ' || c == '\t' || c == '\r' || c == '\f' || c == '\v') {
      ++pos_;
    } else if (comment_ && c == comment_) {
      while (pos_ < s_.size() && s_[pos_] != '\n') ++pos_;
    } else {
      break;
    }
  }
}

std::string_view TextTokens::next() {
  skip_space();
  std::size_t b = pos_;
  while (pos_ < s_.size()) {
    char c = s_[pos_];
    if (c == ' ' || c == '\t' || c == '\r' || c == '\n' || c == '\f' || c == '\v') break;
    if (comment_ && c == comment_) break;
    ++pos_;
  }
  line_ = cur_line_;
  return s_.substr(b, pos_ - b);
}

std::string_view TextTokens::expect(const char* what) {
  std::string_view t = next();
  if (t.empty())
    throw Error("line " + std::to_string(cur_line_) + ": unexpected end of file, expected " + what);
  return t;
}

double TextTokens::next_double(const char* what) {
  std::string_view t = expect(what);
  double v;
  if (!parse_double(t, v))
    throw Error("line " + std::to_string(line_) + ": expected " + what + ", found '" +
                std::string(t.substr(0, 40)) + "'");
  return v;
}

long long TextTokens::next_integer(const char* what) {
  std::string_view t = expect(what);
  long long v;
  if (!parse_integer(t, v))
    throw Error("line " + std::to_string(line_) + ": expected " + what + " (an integer), found '" +
                std::string(t.substr(0, 40)) + "'");
  return v;
}

void TextTokens::skip_line() {
  while (pos_ < s_.size() && s_[pos_] != '\n') ++pos_;
  if (pos_ < s_.size()) {
    ++pos_;
    ++cur_line_;
  }
}

std::string_view TextTokens::rest_of_line() {
  std::size_t b = pos_;
  while (pos_ < s_.size() && s_[pos_] != '\n') ++pos_;
  std::size_t e = pos_;
  if (e > b && s_[e - 1] == '\r') --e;
  if (pos_ < s_.size()) {
    ++pos_;
    ++cur_line_;
  }
  line_ = cur_line_ - 1;
  return s_.substr(b, e - b);
}

bool TextTokens::at_end() {
  skip_space();
  return pos_ >= s_.size();
}

void TextTokens::set_offset(std::size_t p) {
  for (std::size_t i = pos_; i < p && i < s_.size(); ++i)
    if (s_[i] == '\n') ++cur_line_;
  pos_ = p;
}

}  // namespace foldkit
