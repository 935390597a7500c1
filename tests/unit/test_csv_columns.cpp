// read_csv_columns (io/csv_columns.hpp): columns by header name, in the
// order asked; every malformed table refused with its line and column.
#include <gtest/gtest.h>

#include <string>

#include "core/error.hpp"
#include "io/csv_columns.hpp"

using namespace foldkit;

namespace {
std::string error_of(const std::string& text, const std::vector<std::string>& names) {
  try {
    read_csv_columns(text, "t.csv", names);
  } catch (const Error& e) {
    return e.what();
  }
  return "(no error)";
}
}  // namespace

TEST(CsvColumns, NamedColumnsInTheOrderAsked) {
  const std::string text =
      "# a comment\n"
      "\n"
      "lambda, other ,onset_strain\r\n"
      "2, x, 0.25\n"
      "# between rows\n"
      "4,y,1e-1\n";
  const CsvColumns t = read_csv_columns(text, "t.csv", {"onset_strain", "lambda"});
  ASSERT_EQ(t.values.size(), 2u);
  EXPECT_EQ(t.values[0], (std::vector<double>{0.25, 0.1}));
  EXPECT_EQ(t.values[1], (std::vector<double>{2, 4}));
  EXPECT_EQ(t.lines, (std::vector<int>{4, 6}));
}

TEST(CsvColumns, MalformedTablesNameLineColumnAndCell) {
  EXPECT_EQ(error_of("a,b\n1,2\n", {"a", "c"}),
            "t.csv:1: header must name the columns a and c; got 'a,b'");
  EXPECT_EQ(error_of("a,b,c\n1,2\n", {"a"}), "t.csv:2: 2 columns, the header has 3");
  EXPECT_EQ(error_of("a,b\n1,2x\n", {"b"}), "t.csv:2: column b: '2x' is not a number");
  EXPECT_EQ(error_of("a,b\n1,\n", {"b"}), "t.csv:2: column b: '' is not a number");
  EXPECT_EQ(error_of("a,b\n1,1e999\n", {"b"}), "t.csv:2: column b is not finite (1e999)");
  EXPECT_EQ(error_of("a,b\n1,1.2.3\n", {"b"}), "t.csv:2: column b: '1.2.3' is not a number");
  EXPECT_EQ(error_of("a,b\n1,inf\n", {"b"}), "t.csv:2: column b is not finite (inf)");
  EXPECT_EQ(error_of("a,b\nnan,1\n", {"a", "b"}), "t.csv:2: column a is not finite (nan)");
  EXPECT_EQ(error_of("# only a comment\n\n", {"a"}), "t.csv: empty table (no header)");
}

TEST(CsvColumns, SplitTrimsAndKeepsATrailingEmptyCell) {
  EXPECT_EQ(split_csv_line(" a ,b\t,\r"), (std::vector<std::string>{"a", "b", ""}));
  EXPECT_EQ(split_csv_line("a,"), (std::vector<std::string>{"a", ""}));
}
