// core/provenance: the version and command line every output records.
#include "core/provenance.hpp"

#include <gtest/gtest.h>

#include <nlohmann/json.hpp>
#include <stdexcept>

using namespace foldkit;

TEST(ShellJoin, QuotesOnlyWhatTheShellWouldSplitOrExpand) {
  EXPECT_EQ(shell_join({"gi", "s.vtu", "-o", "out/x.json", "--rtol=1e-3"}),
            "gi s.vtu -o out/x.json --rtol=1e-3");
  EXPECT_EQ(shell_join({"gi", "a b.vtu"}), "gi 'a b.vtu'");
  EXPECT_EQ(shell_join({"x", "it's"}), "x 'it'\\''s'");
  EXPECT_EQ(shell_join({"x", ""}), "x ''");
  EXPECT_EQ(shell_join({"x", "$HOME", "*.vtu"}), "x '$HOME' '*.vtu'");
  EXPECT_EQ(shell_join({}), "");
}

TEST(CommandLine, SetFromArgv) {
  const char* argv[] = {"/opt/foldkit/bin/gi", "my surface.vtu", "-q"};
  set_command_line(3, argv);
  EXPECT_EQ(command_line(), "/opt/foldkit/bin/gi 'my surface.vtu' -q");
  EXPECT_FALSE(foldkit_version().empty());
}

TEST(JsonWithProvenance, PrettyObjectGetsALastMemberAtItsIndentation) {
  const char* argv[] = {"gi", "s.vtu"};
  set_command_line(2, argv);
  const std::string in = "{\n  \"gi\": 1.5,\n  \"area\": 2\n}\n";
  const std::string out = json_with_provenance(in);
  EXPECT_EQ(out, "{\n  \"gi\": 1.5,\n  \"area\": 2,\n  \"foldkit\": {\n    \"version\": \"" +
                     foldkit_version() + "\",\n    \"command_line\": \"gi s.vtu\"\n  }\n}\n");
  const auto j = nlohmann::ordered_json::parse(out);
  EXPECT_EQ(j.begin().key(), "gi");  // existing members keep their order
  EXPECT_EQ(j["foldkit"]["command_line"], "gi s.vtu");
}

TEST(JsonWithProvenance, EscapesQuotesAndNewlinesInTheCommand) {
  const char* argv[] = {"x", "a\"b\nc\\"};
  set_command_line(2, argv);
  const auto j = nlohmann::json::parse(json_with_provenance("{\"a\": [1, 2]}"));
  EXPECT_EQ(j["foldkit"]["command_line"], "x 'a\"b\nc\\'");
  EXPECT_EQ(j["a"][1], 2);
}

TEST(JsonWithProvenance, EmptyObjectAndNonObjects) {
  const auto j = nlohmann::json::parse(json_with_provenance("{}"));
  EXPECT_EQ(j.size(), 1u);
  EXPECT_EQ(nlohmann::json::parse(json_with_provenance("{\n}\n")).size(), 1u);
  EXPECT_THROW(json_with_provenance("[1, 2]"), std::invalid_argument);
  EXPECT_THROW(json_with_provenance("  "), std::invalid_argument);
}

TEST(CsvProvenance, TwoCommentLinesNewlineEscaped) {
  const char* argv[] = {"study-table", "a\nb"};
  set_command_line(2, argv);
  EXPECT_EQ(csv_provenance_comment(),
            "# foldkit " + foldkit_version() + "\n# command: study-table 'a\\nb'\n");
}
