#include "compare/json_document.hpp"

#include "core/atomic_file.hpp"
#include "core/error.hpp"

namespace foldkit {

nlohmann::ordered_json parse_json(const std::string& text) {
  try {
    return nlohmann::ordered_json::parse(text);
  } catch (const nlohmann::json::parse_error& e) {
    throw Error(std::string("not valid JSON: ") + e.what());
  } catch (const nlohmann::json::exception& e) {
    // Not only syntax: a number beyond double's range (1E123783) throws
    // out_of_range (found by fuzz_json).
    throw Error(std::string("not valid JSON: ") + e.what());
  }
}

nlohmann::ordered_json read_json(const std::string& path) {
  return with_context("reading " + (path == "-" ? std::string("stdin") : path),
                      [&] { return parse_json(read_file(path)); });
}

}  // namespace foldkit
