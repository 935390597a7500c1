// libFuzzer target: volume-fit's CSV table reader (volume_samples_from_csv).
// Invariant: foldkit::Error, or samples with finite GA, volume and BLL, at
// most one per line of text, each naming its line "fuzz:N".
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <string>

#include "fuzz/fuzz_check.hpp"
#include "measure/volume_fit.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  std::vector<foldkit::VolumeSample> rows;
  if (!foldkit::fuzz::returns([&] { rows = foldkit::volume_samples_from_csv(text, "fuzz"); }))
    return 0;
  std::size_t lines = 1;
  for (char c : text) lines += c == '\n';
  foldkit::fuzz::require(rows.size() < lines, "more rows than lines after the header");
  for (const auto& r : rows) {
    foldkit::fuzz::require(
        std::isfinite(r.ga) && std::isfinite(r.volume_ml) && std::isfinite(r.bll_mm),
        "non-finite sample");
    foldkit::fuzz::require(r.source.rfind("fuzz:", 0) == 0, "sample does not name its line");
  }
  return 0;
}
