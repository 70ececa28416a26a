// DemoOptions refuses what the demo cannot do.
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

}  // namespace
}  // namespace duo::cli::demo
