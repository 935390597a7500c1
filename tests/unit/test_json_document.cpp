// parse_json / read_json (json-diff's reader): order kept, errors worded.
#include <gtest/gtest.h>

#include <cstdio>
#include <fstream>

#include "compare/json_document.hpp"
#include "core/error.hpp"

using namespace foldkit;

TEST(JsonDocument, ParsesAndKeepsOrder) {
  const auto j = parse_json(R"({"b": [1, 2.5, "x"], "a": null})");
  ASSERT_TRUE(j.is_object());
  EXPECT_EQ(j.begin().key(), "b");
  EXPECT_EQ(j["b"][1].get<double>(), 2.5);
  EXPECT_TRUE(j["a"].is_null());
}

TEST(JsonDocument, ErrorsNameTheProblemAndTheFile) {
  try {
    parse_json("{\"a\": ");
    FAIL() << "accepted truncated JSON";
  } catch (const Error& e) {
    EXPECT_EQ(std::string(e.what()).rfind("not valid JSON: ", 0), 0u) << e.what();
  }
  const std::string path = ::testing::TempDir() + "json_document_test.json";
  std::ofstream(path) << "[1, 2,]";
  try {
    read_json(path);
    FAIL() << "accepted a trailing comma";
  } catch (const Error& e) {
    EXPECT_EQ(std::string(e.what()).rfind("reading " + path + ": not valid JSON: ", 0), 0u)
        << e.what();
  }
  std::remove(path.c_str());
  EXPECT_THROW(read_json(path), Error);  // missing file
}

// fuzz_json's finding: a number that overflows double threw nlohmann's
// out_of_range instead of a foldkit Error.
TEST(JsonDocument, NumberOverflowIsAnError) {
  EXPECT_THROW(parse_json("[0.3754332861E123783]"), Error);
  try {
    parse_json("{\"a\": 1E400}");
    FAIL() << "accepted";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("not valid JSON"), std::string::npos) << e.what();
  }
}
