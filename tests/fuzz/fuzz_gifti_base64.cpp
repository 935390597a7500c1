// libFuzzer target: the GIFTI reader on Base64Binary arrays (seeds: what our
// writer produces). The custom mutator mutates the decoded binary values.
// Invariant (tests/fuzz/fuzz_check.hpp): foldkit::Error, or a triangle mesh
// that validates.
#include "fuzz/fuzz_gifti_payload.hpp"
#include "io/base64.hpp"

namespace {
std::string decode(const std::string& text) {
  const auto b = foldkit::base64_decode(text);
  return std::string(b.begin(), b.end());
}
std::string encode(const std::string& raw) {
  return foldkit::base64_encode(raw.data(), raw.size());
}
}  // namespace

FOLDKIT_FUZZ_GIFTI_CODEC_TARGET(decode, encode)
