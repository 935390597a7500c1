#include "io/base64.hpp"

#include <cstring>

#include "core/error.hpp"

namespace foldkit {

namespace {
constexpr char kAlphabet[] = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";

int sextet(char c) {
  if (c >= 'A' && c <= 'Z') return c - 'A';
  if (c >= 'a' && c <= 'z') return c - 'a' + 26;
  if (c >= '0' && c <= '9') return c - '0' + 52;
  if (c == '+') return 62;
  if (c == '/') return 63;
  return -1;
}
bool is_space(char c) {
  return c == ' ' || c == '\n' || c == '\r' || c == '\t';
}

std::string describe(char c) {
  if (c >= 33 && c < 127) return std::string("'") + c + "'";
  return "byte " + std::to_string(static_cast<unsigned char>(c));
}
}  // namespace

std::string base64_encode(const void* data, std::size_t n) {
  const auto* p = static_cast<const std::uint8_t*>(data);
  std::string out;
  out.reserve((n + 2) / 3 * 4);
  std::size_t i = 0;
  for (; i + 3 <= n; i += 3) {
    std::uint32_t v = (std::uint32_t(p[i]) << 16) | (std::uint32_t(p[i + 1]) << 8) | p[i + 2];
    out += kAlphabet[(v >> 18) & 63];
    out += kAlphabet[(v >> 12) & 63];
    out += kAlphabet[(v >> 6) & 63];
    out += kAlphabet[v & 63];
  }
  if (n - i == 1) {
    std::uint32_t v = std::uint32_t(p[i]) << 16;
    out += kAlphabet[(v >> 18) & 63];
    out += kAlphabet[(v >> 12) & 63];
    out += "==";
  } else if (n - i == 2) {
    std::uint32_t v = (std::uint32_t(p[i]) << 16) | (std::uint32_t(p[i + 1]) << 8);
    out += kAlphabet[(v >> 18) & 63];
    out += kAlphabet[(v >> 12) & 63];
    out += kAlphabet[(v >> 6) & 63];
    out += '=';
  }
  return out;
}

bool Base64Reader::at_end() {
  if (ibuf_ < nbuf_) return false;
  while (pos_ < text_.size() && is_space(text_[pos_])) ++pos_;
  return pos_ >= text_.size();
}

bool Base64Reader::next_group() {
  char g[4];
  int k = 0;
  std::size_t start = pos_;
  while (k < 4 && pos_ < text_.size()) {
    char c = text_[pos_++];
    if (is_space(c)) continue;
    if (k == 0) start = pos_ - 1;
    g[k++] = c;
  }
  if (k == 0) return false;
  if (k < 4)
    throw Error("base64 data truncated: " + std::to_string(k) +
                " characters left over at the end (a group has 4)");
  int v[4];
  int pad = 0;
  for (int i = 0; i < 4; ++i) {
    if (g[i] == '=') {
      if (i < 2) throw Error("invalid base64 padding at character " + std::to_string(start));
      v[i] = 0;
      ++pad;
      continue;
    }
    if (pad) throw Error("invalid base64 padding at character " + std::to_string(start));
    v[i] = sextet(g[i]);
    if (v[i] < 0)
      throw Error("invalid base64 character " + describe(g[i]) + " at character " +
                  std::to_string(start + i));
  }
  std::uint32_t w = (std::uint32_t(v[0]) << 18) | (std::uint32_t(v[1]) << 12) |
                    (std::uint32_t(v[2]) << 6) | std::uint32_t(v[3]);
  buf_[0] = static_cast<std::uint8_t>(w >> 16);
  buf_[1] = static_cast<std::uint8_t>(w >> 8);
  buf_[2] = static_cast<std::uint8_t>(w);
  nbuf_ = 3 - pad;
  ibuf_ = 0;
  return true;
}

void Base64Reader::read(void* out, std::size_t n) {
  auto* o = static_cast<std::uint8_t*>(out);
  std::size_t got = 0;
  while (got < n) {
    if (ibuf_ == nbuf_ && !next_group())
      throw Error("base64 data truncated: needed " + std::to_string(n - got) + " more bytes");
    // Fast path: whole groups without whitespace straight into the output.
    while (ibuf_ == nbuf_ && n - got >= 3 && pos_ + 4 <= text_.size()) {
      int a = sextet(text_[pos_]), b = sextet(text_[pos_ + 1]), c = sextet(text_[pos_ + 2]),
          d = sextet(text_[pos_ + 3]);
      if ((a | b | c | d) < 0) break;
      std::uint32_t w = (std::uint32_t(a) << 18) | (std::uint32_t(b) << 12) |
                        (std::uint32_t(c) << 6) | std::uint32_t(d);
      o[got] = static_cast<std::uint8_t>(w >> 16);
      o[got + 1] = static_cast<std::uint8_t>(w >> 8);
      o[got + 2] = static_cast<std::uint8_t>(w);
      got += 3;
      pos_ += 4;
    }
    if (got == n) break;
    if (ibuf_ == nbuf_ && !next_group())
      throw Error("base64 data truncated: needed " + std::to_string(n - got) + " more bytes");
    while (ibuf_ < nbuf_ && got < n) o[got++] = buf_[ibuf_++];
  }
}

std::vector<std::uint8_t> Base64Reader::read_all() {
  std::vector<std::uint8_t> out;
  out.reserve((text_.size() - pos_) / 4 * 3 + 3);
  while (ibuf_ < nbuf_) out.push_back(buf_[ibuf_++]);
  while (next_group())
    for (; ibuf_ < nbuf_; ++ibuf_) out.push_back(buf_[ibuf_]);
  return out;
}

std::vector<std::uint8_t> base64_decode(std::string_view text) {
  return Base64Reader(text).read_all();
}

}  // namespace foldkit
