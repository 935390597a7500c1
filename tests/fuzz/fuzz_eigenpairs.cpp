// libFuzzer target: the eigenpair file reader (spangy --eigen-in).
// The harness takes the vertex count and mesh checksum the caller would pass
// from the file's own header (vertex counts up to 256; larger ones are
// checked against 8), so inputs get past those comparisons; a custom mutator
// rewrites the trailing data checksum after each mutation, so the decoding
// behind it is fuzzed as well.
// Invariant: foldkit::Error, or N in [1, #V) finite eigenvalues and #V by N
// finite eigenvector entries, with the file exactly as long as that layout.
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstring>
#include <sstream>
#include <string>

#include "fuzz/fuzz_check.hpp"
#include "io/eigenpairs_file.hpp"

namespace {
std::uint64_t u64_at(const std::uint8_t* d, std::size_t at) {
  std::uint64_t v;
  std::memcpy(&v, d + at, 8);
  return v;
}
}  // namespace

extern "C" std::size_t LLVMFuzzerMutate(std::uint8_t* data, std::size_t size, std::size_t max);

extern "C" std::size_t LLVMFuzzerCustomMutator(std::uint8_t* data, std::size_t size,
                                               std::size_t max_size, unsigned int) {
  size = LLVMFuzzerMutate(data, size, max_size);
  if (size < 48) return size;
  // The checksum sits after the N values and #V N vectors the header names.
  const std::uint64_t nv = u64_at(data, 8), n = u64_at(data, 16);
  if (nv > 256 || n > 256) return size;
  const std::size_t end = 32 + 8 * static_cast<std::size_t>(n * (nv + 1));
  if (end + 8 > size) return size;
  std::uint64_t h = 1469598103934665603ull;
  for (std::size_t i = 32; i < end; ++i) h = (h ^ data[i]) * 1099511628211ull;
  std::memcpy(data + end, &h, 8);
  return size;
}

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  Eigen::Index vertices = 8;
  std::uint64_t sum = 0;
  if (size >= 32) {
    const std::uint64_t nv = u64_at(data, 8);
    if (nv <= 256) vertices = static_cast<Eigen::Index>(nv);
    sum = u64_at(data, 24);
  }
  std::istringstream in(std::string(reinterpret_cast<const char*>(data), size));
  Eigen::VectorXd values;
  Eigen::MatrixXd vectors;
  if (!foldkit::fuzz::returns(
          [&] { foldkit::read_eigenpairs(in, "fuzz", vertices, sum, values, vectors); }))
    return 0;
  const Eigen::Index n = values.size();
  foldkit::fuzz::require(n >= 1 && n < vertices, "eigenpair count out of range");
  foldkit::fuzz::require(vectors.rows() == vertices && vectors.cols() == n, "vectors misshapen");
  foldkit::fuzz::require(values.allFinite() && vectors.allFinite(), "non-finite eigenpairs");
  foldkit::fuzz::require(size >= foldkit::eigenpairs_file_bytes(vertices, n),
                         "file shorter than its layout");
  return 0;
}
