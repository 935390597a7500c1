// Base64 (RFC 4648) encoding and a tolerant streaming decoder.
//
// The decoder skips whitespace and accepts padding in the middle of the text,
// because VTK writes a header and its data as two base64 streams placed one
// after the other ("AAAA==BBBB..."), while other writers join them into one
// stream. Reading bytes sequentially from Base64Reader handles both.
#pragma once
#include <cstddef>
#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

namespace foldkit {

// Encodes `n` bytes as one padded base64 stream (no line breaks).
std::string base64_encode(const void* data, std::size_t n);

class Base64Reader {
 public:
  explicit Base64Reader(std::string_view text) : text_(text) {}
  // Reads exactly `n` bytes into `out`; throws Error ("base64 data truncated:
  // needed N more bytes" or "invalid base64 character ...") on failure.
  void read(void* out, std::size_t n);
  // Decodes everything that is left.
  std::vector<std::uint8_t> read_all();
  // True when only whitespace is left.
  bool at_end();

 private:
  bool next_group();  // decodes the next 4-character group into buf_
  // Decodes whole plain groups into o (at most max_bytes); returns the bytes.
  std::size_t fast_groups(std::uint8_t* o, std::size_t max_bytes);
  std::string_view text_;
  std::size_t pos_ = 0;
  std::uint8_t buf_[3] = {0, 0, 0};
  int nbuf_ = 0, ibuf_ = 0;
};

// Decodes a whole base64 text (streams may be concatenated).
std::vector<std::uint8_t> base64_decode(std::string_view text);

}  // namespace foldkit
