// core/cli.hpp's App, Option and Check: each forwards to CLI11, so a tool
// declared through them parses, checks and documents its options exactly as
// CLI11 itself would (the values below are CLI11's documented behaviour).
#include <gtest/gtest.h>

#include <CLI/CLI.hpp>
#include <string>
#include <vector>

#include "core/cli.hpp"

using namespace foldkit;

namespace {
// Parses `line` (options only, no program name) on a fresh parser.
struct Parser {
  CLI::App app{"test", "test"};
  cli::App tool{app};
  void parse(const std::string& line) { app.parse(line, false); }
};
}  // namespace

TEST(CliApp, IntRangeAcceptsInsideAndDescribesItself) {
  Parser p;
  int n = 0;
  p.tool.add_option("--n", n, "count")->check(cli::Range(1, 8));
  p.parse("--n 8");
  EXPECT_EQ(n, 8);
  EXPECT_NE(p.app.help().find("INT in [1 - 8]"), std::string::npos);
  Parser q;
  q.tool.add_option("--n", n, "count")->check(cli::Range(1, 8));
  EXPECT_THROW(q.parse("--n 9"), CLI::ValidationError);
}

TEST(CliApp, FloatRangeDescribesItselfAsFloat) {
  Parser p;
  double x = 0;
  p.tool.add_option("--x", x)->check(cli::Range(0.5, 1.0));
  EXPECT_NE(p.app.help().find("FLOAT in [0.5 - 1]"), std::string::npos);
  p.parse("--x 0.75");
  EXPECT_DOUBLE_EQ(x, 0.75);
}

TEST(CliApp, IsMemberOfStringsAndInts) {
  std::string s;
  int k = 0;
  Parser p;
  p.tool.add_option("--s", s)->check(cli::IsMember({"json", "line"}));
  p.tool.add_option("--k", k)->check(cli::IsMember({1, 2}));
  p.parse("--s line --k 2");
  EXPECT_EQ(s, "line");
  EXPECT_EQ(k, 2);
  Parser q;
  q.tool.add_option("--s", s)->check(cli::IsMember({"json", "line"}));
  EXPECT_THROW(q.parse("--s csv"), CLI::ValidationError);
  Parser r;
  r.tool.add_option("--k", k)->check(cli::IsMember({1, 2}));
  EXPECT_THROW(r.parse("--k 3"), CLI::ValidationError);
}

TEST(CliApp, PositiveRefusesZeroNonNegativeAcceptsIt) {
  double a = 1, b = 1;
  Parser p;
  p.tool.add_option("--b", b)->check(cli::NonNegativeNumber);
  p.parse("--b 0");
  EXPECT_EQ(b, 0.0);
  Parser q;
  q.tool.add_option("--a", a)->check(cli::PositiveNumber);
  EXPECT_THROW(q.parse("--a 0"), CLI::ValidationError);
}

TEST(CliApp, SignChecksSayWhatIsWrongInAFewWords) {
  // CLI11's own check printed DBL_MAX with %f: 309 digits.
  auto message = [](const cli::Check& c, const std::string& value) {
    double x = 1;
    Parser p;
    p.tool.add_option("--x", x)->check(c);
    try {
      p.parse("--x " + value);
    } catch (const CLI::ValidationError& e) {
      return std::string(e.what());
    }
    return std::string("accepted");
  };
  EXPECT_EQ(message(cli::PositiveNumber, "-2"), "--x: Value -2 is not positive");
  EXPECT_EQ(message(cli::PositiveNumber, "0"), "--x: Value 0 is not positive");
  EXPECT_EQ(message(cli::PositiveNumber, "1e-300"), "accepted");
  EXPECT_EQ(message(cli::NonNegativeNumber, "-1e-9"), "--x: Value -1e-9 is negative");
  EXPECT_EQ(message(cli::NonNegativeNumber, "0"), "accepted");
  EXPECT_EQ(cli::PositiveNumber.validator().get_description(), "POSITIVE");
  EXPECT_EQ(cli::NonNegativeNumber.validator().get_description(), "NONNEGATIVE");
}

TEST(CliApp, CountRequiredAndExcludes) {
  bool f = false;
  double a = 0, b = 0;
  Parser p;
  cli::Option* flag = p.tool.add_flag("--flag", f, "a flag");
  cli::Option* oa = p.tool.add_option("-a,--alpha", a);
  p.tool.add_option("--beta", b)->excludes(oa);
  p.parse("--flag");
  EXPECT_TRUE(f);
  EXPECT_EQ(flag->count(), 1u);
  EXPECT_EQ(oa->count(), 0u);
  EXPECT_EQ(oa->get_name(), "--alpha");
  Parser q;
  cli::Option* qa = q.tool.add_option("--alpha", a);
  q.tool.add_option("--beta", b)->excludes(qa);
  EXPECT_THROW(q.parse("--alpha 1 --beta 2"), CLI::ExcludesError);
  Parser r;
  r.tool.add_option("--alpha", a)->required();
  EXPECT_THROW(r.parse(""), CLI::RequiredError);
}

TEST(CliApp, VectorsExpectedDelimiterTakeAll) {
  std::vector<double> v;
  std::vector<std::string> names, all;
  Parser p;
  p.tool.add_option("--v", v)->expected(2);
  p.tool.add_option("--names", names)->delimiter(',');
  p.tool.add_option("--all", all)->take_all();
  p.parse("--v 1 2.5 --names a,b --all x --all y");
  EXPECT_EQ(v, (std::vector<double>{1.0, 2.5}));
  EXPECT_EQ(names, (std::vector<std::string>{"a", "b"}));
  EXPECT_EQ(all, (std::vector<std::string>{"x", "y"}));
  Parser q;
  q.tool.add_option("--v", v)->expected(2);
  EXPECT_THROW(q.parse("--v 1"), CLI::ArgumentMismatch);
}

TEST(CliApp, CustomCheckMessageAndTypeName) {
  std::string s;
  auto even_length = [](std::string& v) {
    return v.size() % 2 == 0 ? std::string() : "odd length '" + v + "'";
  };
  Parser p;
  p.tool.add_option("--s", s, "text")->check(cli::Custom(even_length, ""))->type_name("EVEN");
  p.parse("--s ab");
  EXPECT_EQ(s, "ab");
  const std::string help = p.app.help();
  EXPECT_NE(help.find("--s EVEN"), std::string::npos) << help;
  EXPECT_EQ(help.find("TEXT"), std::string::npos) << help;
  Parser q;
  q.tool.add_option("--s", s)->check(cli::Custom(even_length, ""));
  try {
    q.parse("--s abc");
    FAIL() << "odd length accepted";
  } catch (const CLI::ValidationError& e) {
    EXPECT_NE(std::string(e.what()).find("odd length 'abc'"), std::string::npos) << e.what();
  }
  // The description, when given, follows the type in --help.
  Parser r;
  r.tool.add_option("--s", s)->check(cli::Custom(even_length, "EVEN-LENGTH"));
  EXPECT_NE(r.app.help().find("TEXT:EVEN-LENGTH"), std::string::npos) << r.app.help();
}
