// A small XML scanner for the formats we read (VTK XML, GIFTI): elements,
// attributes and text, nothing more (no DTD validation, no namespaces).
//
// Text is kept as a view into the source, so megabytes of base64 are not
// copied. Scanning can stop at the start tag of a named element (VTK's
// <AppendedData encoding="raw"> is followed by raw bytes, not XML).
#pragma once
#include <cstddef>
#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

namespace foldkit {

struct XmlNode {
  std::string name;
  std::vector<std::pair<std::string, std::string>> attributes;  // entities decoded
  std::vector<std::unique_ptr<XmlNode>> children;
  // Character data directly inside this element (concatenated if split by
  // children; CDATA sections included; entities not decoded).
  std::string_view text;
  std::string text_storage;  // used when text is split, else empty
  std::size_t line = 0;      // 1-based line of the start tag, for messages

  const std::string* attribute(std::string_view key) const;
  // Attribute or throw Error "element <name> (line L) lacks attribute 'key'".
  const std::string& required(std::string_view key) const;
  const XmlNode* child(std::string_view name) const;  // first child so named
  std::vector<const XmlNode*> children_named(std::string_view name) const;
};

struct XmlDocument {
  std::unique_ptr<XmlNode> root;
  // When scanning stopped at `stop_at`: offset in the source just after that
  // element's start tag ('>'), and the element itself (attributes only).
  std::optional<std::size_t> stop_offset;
  const XmlNode* stopped = nullptr;
};

// Parses `src`. Throws Error with a line number on malformed XML and on
// elements nested deeper than 256 (hostile input: the tree is freed
// recursively).
XmlDocument xml_parse(std::string_view src, std::string_view stop_at = {});

// s with & < > " replaced by their entities: safe as element text and as a
// double-quoted attribute value (the writers of VTU, GIFTI and .pvd files).
std::string xml_escape(const std::string& s);

}  // namespace foldkit
