// Structural comparison of two JSON documents for golden tests: same object
// keys (order ignored), same array lengths, equal strings/booleans/nulls,
// numbers within a tolerance.
#pragma once
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "core/tolerance.hpp"

namespace foldkit {

struct JsonComparison {
  // Differences in document order of the first file, each starting with its
  // path in jq syntax (".bands[3].power: 1.5 vs 1.6"), at most max_reports.
  std::vector<std::string> reports;
  std::size_t differences = 0;
  bool same() const { return differences == 0; }
};

// Compares b against a. `ignore`: entries starting with '.' are paths whose
// whole subtree is skipped (".runtime"); other entries are member names
// skipped wherever they occur ("runtime_s").
JsonComparison json_compare(const nlohmann::ordered_json& a, const nlohmann::ordered_json& b,
                            const Tolerance& tol, std::size_t max_reports = 10,
                            const std::vector<std::string>& ignore = {});

}  // namespace foldkit
