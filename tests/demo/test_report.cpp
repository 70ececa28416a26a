// DemoOptions refuses what the demo cannot do, and names the runs it makes.
#include <gtest/gtest.h>

#include "demo/demo.hpp"

namespace duo::cli::demo {
namespace {

TEST(DemoOptionsTest, RefusesOtherSpeedsAndControllers) {
  DemoOptions o;
  EXPECT_NO_THROW(o.validate());
  o.speed = "1.0";
  EXPECT_NO_THROW(o.validate());
  for (const char* bad : {"2", "0.5", "max", "1x", ""}) {
    o.speed = bad;
    EXPECT_THROW(o.validate(), std::invalid_argument) << bad;
  }
  o.speed = "1";
  o.controller = "pid";
  EXPECT_THROW(o.validate(), std::invalid_argument);
  o.controller = "model";
  EXPECT_NO_THROW(o.validate());
}

TEST(DemoOptionsTest, RunsFromOneToTwentyAndTheControllersTheyUse) {
  DemoOptions o;
  EXPECT_EQ(o.controllers(), (std::vector<std::string>{"mrac"}));
  EXPECT_FALSE(o.several_runs());
  for (const int bad : {0, -1, 21}) {
    o.runs = bad;
    try {
      o.validate();
      FAIL() << "--runs " << bad << " was accepted";
    } catch (const std::invalid_argument& e) {
      EXPECT_NE(std::string(e.what()).find("--runs"), std::string::npos) << e.what();
    }
  }
  o.runs = 5;
  EXPECT_NO_THROW(o.validate());
  EXPECT_TRUE(o.several_runs());
  o.runs = 1;
  o.compare = true;
  EXPECT_EQ(o.controllers(), (std::vector<std::string>{"mrac", "model"}));
  EXPECT_TRUE(o.several_runs());
}

}  // namespace
}  // namespace duo::cli::demo
