#include "io/base64.hpp"

#include <array>
#include <cstring>

#include "core/error.hpp"

namespace foldkit {

namespace {
constexpr char kAlphabet[] = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";

// The value of each byte as a base64 digit, -1 for anything else: one load
// per character instead of five compares (the decoder was 10% of a short
// grow segment's process time).
constexpr std::array<std::int8_t, 256> kSextet = [] {
  std::array<std::int8_t, 256> t{};
  t.fill(-1);
  for (int i = 0; i < 64; ++i)
    t[static_cast<unsigned char>(kAlphabet[i])] = static_cast<std::int8_t>(i);
  return t;
}();

int sextet(char c) {
  return kSextet[static_cast<unsigned char>(c)];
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
  std::string out((n + 2) / 3 * 4, '=');
  char* q = out.data();
  std::size_t i = 0;
  for (; i + 3 <= n; i += 3, q += 4) {
    const std::uint32_t v = (std::uint32_t(p[i]) << 16) | (std::uint32_t(p[i + 1]) << 8) | p[i + 2];
    q[0] = kAlphabet[(v >> 18) & 63];
    q[1] = kAlphabet[(v >> 12) & 63];
    q[2] = kAlphabet[(v >> 6) & 63];
    q[3] = kAlphabet[v & 63];
  }
  if (n - i >= 1) {  // one or two bytes left: two or three digits, then '=' padding
    const std::uint32_t v =
        (std::uint32_t(p[i]) << 16) | (n - i == 2 ? std::uint32_t(p[i + 1]) << 8 : 0u);
    q[0] = kAlphabet[(v >> 18) & 63];
    q[1] = kAlphabet[(v >> 12) & 63];
    if (n - i == 2) q[2] = kAlphabet[(v >> 6) & 63];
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

std::size_t Base64Reader::fast_groups(std::uint8_t* o, std::size_t max_bytes) {
  // Whole groups of four alphabet characters (no whitespace, no padding)
  // straight into the output; anything else is left to next_group(), which
  // decodes it or names the bad character.
  std::size_t got = 0;
  const char* t = text_.data();
  while (max_bytes - got >= 3 && pos_ + 4 <= text_.size()) {
    const int a = sextet(t[pos_]), b = sextet(t[pos_ + 1]), c = sextet(t[pos_ + 2]),
              d = sextet(t[pos_ + 3]);
    if ((a | b | c | d) < 0) break;
    const std::uint32_t w = (std::uint32_t(a) << 18) | (std::uint32_t(b) << 12) |
                            (std::uint32_t(c) << 6) | std::uint32_t(d);
    o[got] = static_cast<std::uint8_t>(w >> 16);
    o[got + 1] = static_cast<std::uint8_t>(w >> 8);
    o[got + 2] = static_cast<std::uint8_t>(w);
    got += 3;
    pos_ += 4;
  }
  return got;
}

void Base64Reader::read(void* out, std::size_t n) {
  auto* o = static_cast<std::uint8_t*>(out);
  std::size_t got = 0;
  while (got < n) {
    if (ibuf_ < nbuf_) {  // bytes left of a group decoded before
      o[got++] = buf_[ibuf_++];
      continue;
    }
    got += fast_groups(o + got, n - got);
    if (got == n) break;
    if (!next_group())
      throw Error("base64 data truncated: needed " + std::to_string(n - got) + " more bytes");
  }
}

std::vector<std::uint8_t> Base64Reader::read_all() {
  // At most 3 bytes per 4 characters left, plus the buffered ones.
  std::vector<std::uint8_t> out((text_.size() - pos_) / 4 * 3 + 3);
  std::size_t n = 0;
  for (;;) {
    while (ibuf_ < nbuf_) out[n++] = buf_[ibuf_++];
    n += fast_groups(out.data() + n, out.size() - n);
    if (!next_group()) break;
  }
  out.resize(n);
  return out;
}

std::vector<std::uint8_t> base64_decode(std::string_view text) {
  return Base64Reader(text).read_all();
}

}  // namespace foldkit
