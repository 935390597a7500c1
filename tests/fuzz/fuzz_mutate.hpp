// Helpers for the custom mutators of targets whose inputs carry encoded
// payloads (GIFTI base64 and zlib data, PNG chunks): libFuzzer's own byte
// mutations would almost never survive the encoding or checksum, so these
// decode a payload, let libFuzzer mutate the decoded bytes, and encode again.
#pragma once
#include <cstddef>
#include <cstdint>
#include <cstring>
#include <random>
#include <string>

extern "C" std::size_t LLVMFuzzerMutate(std::uint8_t* data, std::size_t size, std::size_t max);

namespace foldkit::fuzz {

// `s` mutated by libFuzzer, growing by at most `grow` bytes.
inline std::string mutate(std::string s, std::size_t grow = 64) {
  const std::size_t n = s.size();
  s.resize(n + grow);
  const std::size_t m = LLVMFuzzerMutate(reinterpret_cast<std::uint8_t*>(s.data()), n, s.size());
  s.resize(m);
  return s;
}

// Copies `s` into libFuzzer's buffer; the plain mutation result when it does
// not fit.
inline std::size_t emit(const std::string& s, std::uint8_t* data, std::size_t size,
                        std::size_t max) {
  if (s.size() > max) return LLVMFuzzerMutate(data, size, max);
  std::memcpy(data, s.data(), s.size());
  return s.size();
}

}  // namespace foldkit::fuzz
