// libFuzzer target: json-diff's reader (parse_json) and comparison.
// Invariant: foldkit::Error, or a document that json_compare finds equal to
// itself and to its own re-serialisation at zero tolerance (what json-diff
// promises for identical files).
#include <cstddef>
#include <cstdint>
#include <string>

#include "compare/json_compare.hpp"
#include "compare/json_document.hpp"
#include "fuzz/fuzz_check.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  nlohmann::ordered_json doc;
  if (!foldkit::fuzz::returns([&] { doc = foldkit::parse_json(text); })) return 0;
  const foldkit::Tolerance exact{0, 0};
  const auto self = foldkit::json_compare(doc, doc, exact);
  foldkit::fuzz::require(self.same() && self.reports.empty(), "a document differs from itself");
  nlohmann::ordered_json again;
  foldkit::fuzz::require(foldkit::fuzz::returns([&] { again = foldkit::parse_json(doc.dump()); }),
                         "the re-serialised document does not parse");
  const auto round = foldkit::json_compare(doc, again, exact);
  foldkit::fuzz::require(round.same(), "a document differs from its re-serialisation");
  return 0;
}
