// xml_parse against hostile nesting: the tree is freed recursively, so depth
// is bounded (256) and a document a million deep is refused, not a crash.
#include <gtest/gtest.h>

#include <string>

#include "core/error.hpp"
#include "io/xml_scan.hpp"

using namespace foldkit;

namespace {
std::string nested(std::size_t depth) {
  std::string s;
  for (std::size_t i = 0; i < depth; ++i) s += "<a>";
  for (std::size_t i = 0; i < depth; ++i) s += "</a>";
  return s;
}
}  // namespace

TEST(XmlScan, NestingUpTo256IsRead) {
  const XmlDocument d = xml_parse(nested(256));
  const XmlNode* n = d.root.get();
  int depth = 0;
  while (n) {
    ++depth;
    n = n->child("a");
  }
  EXPECT_EQ(depth, 256);
}

TEST(XmlScan, DeeperNestingIsRefused) {
  for (std::size_t depth : {257u, 1000000u}) {
    try {
      xml_parse(nested(depth));
      FAIL() << "depth " << depth << " accepted";
    } catch (const Error& e) {
      EXPECT_NE(std::string(e.what()).find("nested deeper than 256"), std::string::npos)
          << e.what();
    }
  }
}

// Character references decode to their ASCII character ('?' beyond ASCII);
// malformed ones are refused with a foldkit Error (a fuzz finding: std::stoul
// threw its own exceptions, test_fuzz_regressions).
TEST(XmlScan, CharacterReferences) {
  const XmlDocument d = xml_parse("<a b=\"&#65;&#x42;&#X43;&amp;&#233;\"/>");
  ASSERT_NE(d.root->attribute("b"), nullptr);
  EXPECT_EQ(*d.root->attribute("b"), "ABC&?");
  for (const char* bad : {"&#;", "&#x;", "&#6a;", "&#x-1;", "&#1114112;"}) {
    try {
      xml_parse(std::string("<a b=\"") + bad + "\"/>");
      FAIL() << bad << " accepted";
    } catch (const Error& e) {
      EXPECT_NE(std::string(e.what()).find("bad character reference"), std::string::npos)
          << e.what();
    }
  }
}
