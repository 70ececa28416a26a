// What every program does with input it refuses (duo/common/input.hpp, app.hpp): raw bytes
// escaped, numbers short, one wording per path problem, numeric options range-checked once.
#include <gtest/gtest.h>
#include <limits.h>
#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <fstream>

#include "duo/common/app.hpp"
#include "duo/common/config.hpp"
#include "duo/common/input.hpp"

namespace duo::input {
namespace {

namespace fs = std::filesystem;

fs::path scratch(const std::string& name) {
  const fs::path dir =
      fs::temp_directory_path() / ("duo-input-test-" + std::to_string(::getpid()) + "-" + name);
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir;
}

TEST(Printable, EscapesControlCharactersAndBadUtf8AndKeepsGoodUtf8) {
  EXPECT_EQ(printable("lab-8.yaml"), "lab-8.yaml");
  EXPECT_EQ(printable(std::string("a\nb\tc\x1b[31m\x7f", 11)), "a\\nb\\tc\\x1B[31m\\x7F");
  EXPECT_EQ(printable(std::string("\0\xff\xfe", 3)), "\\x00\\xFF\\xFE");
  EXPECT_EQ(printable("m\xc2\xb2 \xe2\x86\x92 ok"), "m\xc2\xb2 \xe2\x86\x92 ok");  // m², →
  EXPECT_EQ(printable("\xc2"), "\\xC2");  // a sequence cut short
}

TEST(Printable, CutsLongTextShort) {
  EXPECT_EQ(printable(std::string(1000, 'x'), 10), "xxxxxxxxxx...");
  EXPECT_EQ(printable(std::string(10, 'x'), 10), "xxxxxxxxxx");
}

// A path says which file is meant only when whole: a deep one is not cut at 80 characters.
TEST(Printable, KeepsAWholePath) {
  const std::string deep = "/srv/ci/" + std::string(200, 'd') + "/usr/share/tetherduo/none.yaml";
  EXPECT_EQ(printable_path(deep), deep);
  EXPECT_EQ(path_message(deep, "no such file"), deep + ": no such file");
  EXPECT_EQ(printable_path(std::string(PATH_MAX + 10, 'x')), std::string(PATH_MAX, 'x') + "...");
}

TEST(Number, SixSignificantDigitsAndNamedSpecials) {
  EXPECT_EQ(number(1e308), "1e+308");
  EXPECT_EQ(number(0.1 + 0.2), "0.3");
  EXPECT_EQ(number(1450), "1450");
  EXPECT_EQ(number(1e8), "100000000");
  EXPECT_EQ(number(1e-9), "1e-09");
  EXPECT_EQ(number(-0.5), "-0.5");
  EXPECT_EQ(number(std::nan("")), "nan");
  EXPECT_EQ(number(-HUGE_VAL), "-inf");
}

TEST(FileProblem, OneWordingPerProblem) {
  const fs::path dir = scratch("files");
  std::ofstream(dir / "ok.yaml") << "a: 1\n";
  EXPECT_EQ(file_problem(dir / "ok.yaml"), "");
  EXPECT_EQ(file_problem(dir / "missing.yaml"), "no such file");
  EXPECT_EQ(file_problem(dir), "is a directory, not a file");
  EXPECT_EQ(file_problem("/dev/null"), "is not a regular file");
  EXPECT_EQ(file_problem(""), "the name is empty");
  EXPECT_EQ(output_problem(dir / "new.json"), "");
  EXPECT_EQ(output_problem(dir), "is a directory, not a file");
  EXPECT_EQ(output_problem(dir / "no" / "new.json"),
            "its directory " + (dir / "no").string() + " does not exist");
  EXPECT_EQ(path_message(dir / "missing.yaml", "no such file"),
            (dir / "missing.yaml").string() + ": no such file");
  fs::remove_all(dir);
}

TEST(ErrorLine, EscapesWhatTheInputBroughtAndStaysShort) {
  EXPECT_EQ(app::error_line("x: got '\x1b]0;pwned\x07'"), "error: x: got '\\x1B]0;pwned\\x07'");
  EXPECT_EQ(app::error_line("two\nlines"), "error: two lines");
  EXPECT_LT(app::error_line(std::string(100000, 'a')).size(), 420u);
}

// The options' checks, as a program parses them: one line naming the option, exit 2.
struct Parsed {
  bool ok{false};
  std::string what;
};

Parsed parse(const CLI::Validator& check, const std::string& value) {
  CLI::App app{"test", "test"};
  std::string v;
  app.add_option("--x", v)->check(check);
  try {
    // CLI11 takes reversed arguments; "--x=-inf" keeps "-inf" from reading as an option.
    if (!value.empty() && value[0] == '-') {
      app.parse(std::vector<std::string>{"--x=" + value});
    } else {
      app.parse(std::vector<std::string>{value, "--x"});
    }
    return {true, ""};
  } catch (const CLI::ParseError& e) {
    return {false, app::error_line(e.what())};
  }
}

TEST(NumberIn, RefusesNanInfinitiesAndWhatTheRuleRefuses) {
  const auto timeout = app::number_in(config::Rule::above_up_to(0, 86400), "s");
  EXPECT_TRUE(parse(timeout, "60").ok);
  EXPECT_EQ(parse(timeout, "1e308").what, "error: --x: must be in (0, 86400] s, got 1e+308");
  EXPECT_EQ(parse(timeout, "nan").what, "error: --x: must be a finite number, got nan");
  EXPECT_EQ(parse(timeout, "-inf").what, "error: --x: must be a finite number, got -inf");
  EXPECT_EQ(parse(timeout, "0").what, "error: --x: must be in (0, 86400] s, got 0");
  EXPECT_EQ(parse(timeout, "ten\x01").what, "error: --x: expected a number, got 'ten\\x01'");
  EXPECT_EQ(parse(timeout, "").what, "error: --x: expected a number, got ''");
}

TEST(PathChecks, SayWhatTheReadersSay) {
  const fs::path dir = scratch("checks");
  EXPECT_EQ(parse(app::readable_file(), dir.string()).what,
            "error: --x: " + dir.string() + ": is a directory, not a file");
  EXPECT_EQ(parse(app::readable_file(), (dir / "none").string()).what,
            "error: --x: " + (dir / "none").string() + ": no such file");
  EXPECT_EQ(parse(app::output_file(), dir.string()).what,
            "error: --x: " + dir.string() + ": is a directory, not a file");
  EXPECT_TRUE(parse(app::output_file(), (dir / "trace.jsonl").string()).ok);
  EXPECT_EQ(parse(app::not_empty(), "").what, "error: --x: must not be empty");
  fs::remove_all(dir);
}

TEST(ConfigError, EscapesRawBytesOfTheFile) {
  const config::ConfigError e("f.yaml", "name", std::string("got '\x1b[2J\xff'"));
  EXPECT_STREQ(e.what(), "error: f.yaml: name: got '\\x1B[2J\\xFF'");
}

}  // namespace
}  // namespace duo::input
