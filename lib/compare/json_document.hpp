// Reading a JSON document for comparison (json-diff): the whole text parsed
// with nlohmann-json, keys kept in file order.
#pragma once
#include <nlohmann/json.hpp>
#include <string>

namespace foldkit {

// Parses `text`; throws Error "not valid JSON: <parser's message>" otherwise.
nlohmann::ordered_json parse_json(const std::string& text);

// Reads and parses `path` ("-" = stdin); errors start "reading <path>: "
// ("reading stdin: " for "-").
nlohmann::ordered_json read_json(const std::string& path);

}  // namespace foldkit
