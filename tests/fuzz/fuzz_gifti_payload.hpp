// The shared part of the GIFTI targets (fuzz_gifti_ascii, _base64, _gzip):
// the reader's invariant, and a custom mutator that, half of the time,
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
