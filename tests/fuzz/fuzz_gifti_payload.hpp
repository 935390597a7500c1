// The shared part of the GIFTI targets (fuzz_gifti_ascii, _base64, _gzip):
// the reader's invariant, their entry points (the macros at the end), and a
// custom mutator that, half of the time,
// decodes the text of one <Data> element with `decode`, mutates the decoded
// bytes and encodes them back with `encode` (so the binary values and the
// compressed stream's contents get fuzzed, not only the base64 alphabet).
#pragma once
#include <cstddef>
#include <cstdint>
#include <random>
#include <string>
#include <vector>

#include "fuzz/fuzz_check.hpp"
#include "fuzz/fuzz_mutate.hpp"
#include "io/formats.hpp"

namespace foldkit::fuzz {

// A GIFTI file gives a surface: foldkit::Error, or a triangle mesh that
// validates.
inline void fuzz_gifti(const std::uint8_t* data, std::size_t size) {
  const std::string bytes(reinterpret_cast<const char*>(data), size);
  Mesh m;
  if (!fuzz_mesh_format(gifti_format(), bytes, &m)) return;
  require(m.num_cells() == 0 || m.is_surface(), "GIFTI gave tetrahedra");
}

// decode: text -> bytes (throws on bad input); encode: bytes -> text.
template <class Decode, class Encode>
std::size_t mutate_gifti(std::uint8_t* data, std::size_t size, std::size_t max, unsigned seed,
                         Decode decode, Encode encode) {
  std::minstd_rand rng(seed);
  std::string s(reinterpret_cast<const char*>(data), size);
  std::vector<std::pair<std::size_t, std::size_t>> payloads;  // [begin, end) of <Data> text
  for (std::size_t at = s.find("<Data>"); at != std::string::npos; at = s.find("<Data>", at)) {
    const std::size_t end = s.find("</Data>", at);
    if (end == std::string::npos) break;
    payloads.emplace_back(at + 6, end);
    at = end;
  }
  if (payloads.empty() || rng() % 2) return LLVMFuzzerMutate(data, size, max);
  const auto [b, e] = payloads[rng() % payloads.size()];
  std::string raw;
  try {
    raw = decode(s.substr(b, e - b));
  } catch (...) {
    return LLVMFuzzerMutate(data, size, max);
  }
  const std::string text = encode(mutate(raw));
  return emit(s.substr(0, b) + text + s.substr(e), data, size, max);
}

}  // namespace foldkit::fuzz

// The entry points of a GIFTI target, defined by these macros because
// libFuzzer finds them by their extern "C" names in the target's own file.
// FOLDKIT_FUZZ_GIFTI_TARGET(): the test of one input (fuzz_gifti).
#define FOLDKIT_FUZZ_GIFTI_TARGET()                                                   \
  extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) { \
    foldkit::fuzz::fuzz_gifti(data, size);                                            \
    return 0;                                                                         \
  }
// FOLDKIT_FUZZ_GIFTI_CODEC_TARGET(decode, encode): the same for arrays whose
// <Data> text is encoded, plus the custom mutator that mutates the decoded
// values (mutate_gifti; decode and encode: std::string(const std::string&)).
#define FOLDKIT_FUZZ_GIFTI_CODEC_TARGET(decode, encode)                                \
  extern "C" std::size_t LLVMFuzzerCustomMutator(std::uint8_t* data, std::size_t size, \
                                                 std::size_t max, unsigned int seed) { \
    return foldkit::fuzz::mutate_gifti(data, size, max, seed, decode, encode);         \
  }                                                                                    \
  FOLDKIT_FUZZ_GIFTI_TARGET()
