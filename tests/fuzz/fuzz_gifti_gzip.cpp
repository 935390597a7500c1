// libFuzzer target: the GIFTI reader on GZipBase64Binary arrays (zlib streams
// in base64; seeds: our writer's files re-encoded). The custom mutator
// inflates one array, mutates the values and deflates them again, so the
// decoded contents get fuzzed instead of only zlib's error paths.
// Invariant (tests/fuzz/fuzz_check.hpp): foldkit::Error, or a triangle mesh
// that validates.
#include "fuzz/fuzz_gifti_payload.hpp"
#include "io/base64.hpp"
#include "io/zlib_codec.hpp"

namespace {
std::string decode(const std::string& text) {
  const auto z = foldkit::base64_decode(text);
  const auto b = foldkit::zlib_uncompress(z.data(), z.size());
  return std::string(b.begin(), b.end());
}
std::string encode(const std::string& raw) {
  const auto z = foldkit::zlib_compress(raw.data(), raw.size());
  return foldkit::base64_encode(z.data(), z.size());
}
}  // namespace

FOLDKIT_FUZZ_GIFTI_CODEC_TARGET(decode, encode)
