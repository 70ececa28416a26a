// The field-list config library: one list per struct drives reading, refusing, validating and
// printing.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <fstream>

#include "duo/common/config.hpp"

namespace {

using duo::config::ConfigError;
using duo::config::Rule;
using ::testing::HasSubstr;

enum class Source { kOdom, kJointStates };
constexpr auto enum_table(Source) {
  return std::array{std::pair{Source::kOdom, "odom"},
                    std::pair{Source::kJointStates, "joint_states"}};
}

struct Wheel {
  int id{1};
  std::string joint{"left_wheel"};
  template <typename A>
  void describe(A& a) {
    a.field("id", id, "", Rule::in(0, 252), "servo ID");
    a.field("joint", joint, "", Rule::non_empty(), "joint name");
  }
};

struct Loop {
  double rate{500};
  double timeout{0.05};
  std::optional<int> n;  // auto
  bool low_latency{true};
  Source source{Source::kOdom};
  std::string kind{"mrac"};
  std::array<double, 2> gains{1, 2};
  std::uint8_t small{3};
  std::size_t big{5};
  Wheel wheel;
  template <typename A>
  void describe(A& a) {
    a.field("rate", rate, "Hz", Rule::in(10, 2000), "loop rate");
    a.field("timeout", timeout, "s", Rule::positive(), "command timeout");
    a.field("n", n, "", Rule::at_least(2), "points, or auto");
    a.field("low_latency", low_latency, "", {}, "");
    a.field("source", source, "", {}, "velocity source");
    a.field("kind", kind, "", Rule::one_of({"mrac", "model"}), "controller");
    a.field("gains", gains, "1/s", Rule::non_negative(), "two channels");
    a.field("small", small, "", {}, "a byte");
    a.field("big", big, "", {}, "a size");
    a.section("wheel", wheel, "the wheel");
    a.check(timeout * rate >= 1, "timeout", "must last at least one cycle");
  }
};

std::string refusal(const std::string& yaml) {
  try {
    duo::config::read_text<Loop>(yaml, "t.yaml", "loop");
  } catch (const ConfigError& e) {
    return e.what();
  }
  return "accepted";
}

TEST(ConfigFields, ReadsGivenKeysOverTheDefaults) {
  const auto c = duo::config::read_text<Loop>(
      "loop: {rate: 250, n: 40, low_latency: false, source: joint_states, kind: model,\n"
      "       gains: [3, 4], small: 200, big: 4000000000, wheel: {id: 7}}\n",
      "t.yaml", "loop");
  EXPECT_EQ(c.rate, 250);
  EXPECT_EQ(c.timeout, 0.05);
  EXPECT_EQ(c.n, 40);
  EXPECT_FALSE(c.low_latency);
  EXPECT_EQ(c.source, Source::kJointStates);
  EXPECT_EQ(c.kind, "model");
  EXPECT_EQ(c.gains[1], 4);
  EXPECT_EQ(c.small, 200);
  EXPECT_EQ(c.big, 4000000000u);
  EXPECT_EQ(c.wheel.id, 7);
  EXPECT_EQ(c.wheel.joint, "left_wheel");
  EXPECT_FALSE(duo::config::read_text<Loop>("loop: {n: auto}\n", "t.yaml", "loop").n);
}

TEST(ConfigFields, AnAbsentFileOrSectionKeepsEveryDefault) {
  const auto a = duo::config::read_file<Loop>("", "loop");
  EXPECT_EQ(a.rate, 500);
  const auto b = duo::config::read_text<Loop>("loop:\n", "t.yaml", "loop");
  EXPECT_EQ(b.wheel.id, 1);
}

TEST(ConfigFields, EachRefusalIsOneLineNamingFileKeyPathRuleAndValue) {
  EXPECT_EQ(refusal("loop: {rate: 5}"),
            "error: t.yaml: loop.rate: must be in [10, 2000] Hz, got 5");
  EXPECT_EQ(refusal("loop: {timeout: 0}"), "error: t.yaml: loop.timeout: must be > 0 s, got 0");
  EXPECT_EQ(refusal("loop: {rat: 5}"),
            "error: t.yaml: loop.rat: unknown key (did you mean 'rate'?)");
  EXPECT_EQ(refusal("lop: {}"), "error: t.yaml: lop: unknown key (did you mean 'loop'?)");
  EXPECT_EQ(refusal("loop: {wheel: {jiont: a}}"),
            "error: t.yaml: loop.wheel.jiont: unknown key (did you mean 'joint'?)");
  EXPECT_EQ(refusal("loop: {wheel: {id: 300}}"),
            "error: t.yaml: loop.wheel.id: must be in [0, 252], got 300");
  EXPECT_EQ(refusal("loop: {rate: fast}"), "error: t.yaml: loop.rate: expected a number, got fast");
  EXPECT_EQ(refusal("loop: {rate: .nan}"),
            "error: t.yaml: loop.rate: must be a finite number, got .nan");
  EXPECT_EQ(refusal("loop: {n: 1.5}"), "error: t.yaml: loop.n: expected a whole number, got 1.5");
  EXPECT_EQ(refusal("loop: {small: 256}"),
            "error: t.yaml: loop.small: must be a whole number in [0, 255], got 256");
  EXPECT_EQ(refusal("loop: {big: -1}"),
            "error: t.yaml: loop.big: must be a whole number in [0, 18446744073709551615], got -1");
  EXPECT_EQ(refusal("loop: {low_latency: maybe}"),
            "error: t.yaml: loop.low_latency: expected true or false, got maybe");
  EXPECT_EQ(refusal("loop: {source: wheels}"),
            "error: t.yaml: loop.source: must be one of odom, joint_states, got wheels");
  EXPECT_EQ(refusal("loop: {kind: pid}"),
            "error: t.yaml: loop.kind: must be one of mrac, model, got 'pid'");
  EXPECT_EQ(refusal("loop: {gains: [1]}"),
            "error: t.yaml: loop.gains: expected a list of 2 numbers, got [1]");
  EXPECT_EQ(refusal("loop: {gains: [1, -1]}"),
            "error: t.yaml: loop.gains: item 1 must be >= 0 1/s, got -1");
  EXPECT_EQ(refusal("loop: {wheel: {joint: ''}}"),
            "error: t.yaml: loop.wheel.joint: must not be empty");
  EXPECT_EQ(refusal("loop: {rate: 10, timeout: 0.01}"),
            "error: t.yaml: loop.timeout: must last at least one cycle");
  EXPECT_EQ(refusal("loop: {rate: 10, rate: 20}"), "error: t.yaml: loop.rate: duplicate key");
  EXPECT_EQ(refusal("loop: [1, 2]"), "error: t.yaml: loop: expected a mapping of keys, got [1, 2]");
  EXPECT_THAT(refusal("loop: {rate: [1,\n"), HasSubstr("error: t.yaml: not valid YAML"));
  EXPECT_EQ(refusal("loop: {\"a\nb\": 1}").find('\n'), std::string::npos);
}

TEST(ConfigFields, UnreadableFilesAreRefusedByName) {
  try {
    duo::config::read_file<Loop>("/nonexistent/duo.yaml", "loop");
    FAIL();
  } catch (const ConfigError& e) {
    EXPECT_STREQ(e.what(), "error: /nonexistent/duo.yaml: no such file");
  }
}

TEST(ConfigFields, ValidateAppliesTheSameRulesToAStructBuiltInCode) {
  Loop c;
  EXPECT_NO_THROW(duo::config::validate(c, "request", "loop"));
  c.wheel.id = -1;
  try {
    duo::config::validate(c, "request", "loop");
    FAIL();
  } catch (const ConfigError& e) {
    EXPECT_STREQ(e.what(), "error: request: loop.wheel.id: must be in [0, 252], got -1");
  }
  Loop d;
  d.timeout = 0.001;
  EXPECT_THROW(duo::config::validate(d, "request"), ConfigError);
}

TEST(ConfigFields, PrintedConfigReadsBackToTheSameValues) {
  Loop c;
  c.rate = 250;
  c.n = 12;
  c.kind = "model";
  c.wheel.joint = "a: b";  // needs quoting
  const std::string yaml = duo::config::to_yaml(c, "loop");
  EXPECT_THAT(yaml, HasSubstr("  rate: 250  # loop rate [Hz] (in [10, 2000]; default 500)\n"));
  EXPECT_THAT(yaml, HasSubstr("  timeout: 0.05  # command timeout [s] (> 0)\n"));
  EXPECT_THAT(yaml, HasSubstr("  n: 12  # points, or auto (>= 2; default auto)\n"));
  EXPECT_THAT(yaml, HasSubstr("  wheel:  # the wheel\n    id: 1  # servo ID (in [0, 252])\n"));
  const auto back = duo::config::read_text<Loop>(yaml, "printed", "loop");
  EXPECT_EQ(back.rate, 250);
  EXPECT_EQ(back.n, 12);
  EXPECT_EQ(back.kind, "model");
  EXPECT_EQ(back.wheel.joint, "a: b");
  EXPECT_EQ(back.gains, c.gains);
}

TEST(ConfigFields, NumbersPrintAsWritten) {
  EXPECT_EQ(duo::config::format_number(0.1), "0.1");
  EXPECT_EQ(duo::config::format_number(1e7), "1e+07");  // yaml-cpp reads it back
  EXPECT_EQ(duo::config::format_number(1.5e-7), "1.5e-07");
}

}  // namespace
