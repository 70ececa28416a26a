#include <gtest/gtest.h>

#include <numbers>

#include "duo/core/geometry.hpp"

namespace {

using duo::core::interpolate;
using duo::core::Pose2;
constexpr double kPi = std::numbers::pi;

TEST(PoseInterpolation, PositionLinearHeadingTheShortWayWrapped) {
  const Pose2 a{0.0, 1.0, kPi - 0.1}, b{2.0, -1.0, -kPi + 0.1};  // 0.2 rad apart across pi
  const Pose2 mid = interpolate(a, b, 0.5);
  EXPECT_DOUBLE_EQ(mid.x, 1.0);
  EXPECT_DOUBLE_EQ(mid.y, 0.0);
  EXPECT_NEAR(mid.phi, kPi, 1e-12);
  EXPECT_NEAR(interpolate(a, b, 0.75).phi, -kPi + 0.05, 1e-12);
  EXPECT_EQ(interpolate(a, b, 0.0), a);
  EXPECT_NEAR(interpolate(a, b, 2.0).x, 4.0, 1e-12);  // extrapolates
}

}  // namespace
