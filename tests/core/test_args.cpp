#include <gtest/gtest.h>

#include "cli/args.hpp"

namespace {
std::string parse(usv::cli::ArgParser& parser, std::vector<std::string> words) {
  std::vector<char*> argv;
  static std::string program = "prog";
  argv.push_back(program.data());
  for (auto& word : words) argv.push_back(word.data());
  return parser.parse(static_cast<int>(argv.size()), argv.data());
}
}  // namespace

TEST(ArgParser, ReadsTypedOptionsAndFlags) {
  std::string model;
  double warp = 1.0;
  int runs = 10;
  bool sync = false;
  usv::cli::ArgParser parser("prog", "test");
  parser.option("--model", model, "model", "FILE", true);
  parser.option("--time-warp", warp, "warp");
  parser.option("--runs", runs, "runs");
  parser.flag("--sync", sync, "sync");
  EXPECT_EQ(parse(parser, {"--model", "a.yaml", "--time-warp=2.5", "--runs", "7", "--sync"}), "");
  EXPECT_EQ(model, "a.yaml");
  EXPECT_DOUBLE_EQ(warp, 2.5);
  EXPECT_EQ(runs, 7);
  EXPECT_TRUE(sync);
  EXPECT_TRUE(parser.given("--runs"));
}

TEST(ArgParser, RejectsBadInputWithAClearMessage) {
  std::string model;
  int runs = 10;
  usv::cli::ArgParser parser("prog", "test");
  parser.option("--model", model, "model", "FILE", true);
  parser.option("--runs", runs, "runs");
  EXPECT_EQ(parse(parser, {"--runs", "3"}), "missing required option --model");
  EXPECT_EQ(parse(parser, {"--model", "m", "--runs", "x"}), "option --runs: 'x' is not a number");
  EXPECT_EQ(parse(parser, {"--model", "m", "--runs", "2.5"}),
            "option --runs: '2.5' is not a whole number");
  EXPECT_EQ(parse(parser, {"--bogus"}), "unknown argument '--bogus'");
  EXPECT_EQ(parse(parser, {"--help"}), "help");
  EXPECT_NE(parser.usage().find("--model FILE"), std::string::npos);
}
