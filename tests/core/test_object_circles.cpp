// The object circles of scenario.md: bounding circle size/sqrt(2) plus margin, merged.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>

#include "duo/core/scenario.hpp"

namespace duo::core {
namespace {

using ::testing::ElementsAre;

ObjectSpec at(double x, double y, double size = 0.05) { return {Vec2(x, y), size, std::nullopt}; }

TEST(ObjectCircles, AreTheBoundingCirclePlusTheMargin) {
  const auto circles = merge_object_circles({at(1, 1), at(3, 1, 0.1)}, 0.2);
  ASSERT_EQ(circles.size(), 2u);
  EXPECT_NEAR(circles[0].radius, 0.05 / std::sqrt(2.0) + 0.2, 1e-12);
  EXPECT_NEAR(circles[1].radius, 0.1 / std::sqrt(2.0) + 0.2, 1e-12);
  EXPECT_THAT(circles[0].objects, ElementsAre(0));
  EXPECT_THAT(circles[1].objects, ElementsAre(1));
}

TEST(ObjectCircles, OverlappingPairBecomesTheSmallestEnclosingCircle) {
  // Radii r = 0.05/sqrt2 + 0.2 each, centres 0.3 apart: the enclosing circle spans
  // 0.3 + 2r, centred between them.
  const double r = 0.05 / std::sqrt(2.0) + 0.2;
  const auto circles = merge_object_circles({at(1, 1), at(1.3, 1)}, 0.2);
  ASSERT_EQ(circles.size(), 1u);
  EXPECT_NEAR(circles[0].radius, 0.15 + r, 1e-12);
  EXPECT_NEAR(circles[0].center.x(), 1.15, 1e-12);
  EXPECT_NEAR(circles[0].center.y(), 1.0, 1e-12);
  EXPECT_THAT(circles[0].objects, ElementsAre(0, 1));
}

TEST(ObjectCircles, MergingRepeatsUntilNoneOverlap) {
  // 0 and 1 overlap; their merged circle then reaches 2, which did not overlap either alone.
  const double r = 0.05 / std::sqrt(2.0) + 0.2;
  const double gap = 2 * r + 0.01;  // object 2 sits just clear of object 1
  const auto circles = merge_object_circles({at(1, 1), at(1.4, 1), at(1.4, 1 + gap)}, 0.2);
  ASSERT_EQ(circles.size(), 1u);
  EXPECT_THAT(circles[0].objects, ElementsAre(0, 1, 2));
  // Every original circle lies inside the result.
  for (const auto& o : {at(1, 1), at(1.4, 1), at(1.4, 1 + gap)}) {
    EXPECT_LE((o.position - circles[0].center).norm() + r, circles[0].radius + 1e-12);
  }
}

TEST(ObjectCircles, CirclesThatOnlyTouchStayApart) {
  const double r = 0.05 / std::sqrt(2.0) + 0.2;
  const auto circles = merge_object_circles({at(1, 1), at(1 + 2 * r + 1e-9, 1)}, 0.2);
  EXPECT_EQ(circles.size(), 2u);
}

TEST(ObjectCircles, AContainedCircleIsAbsorbed) {
  const auto circles = merge_object_circles({at(1, 1, 0.8), at(1.05, 1)}, 0.1);
  ASSERT_EQ(circles.size(), 1u);
  EXPECT_NEAR(circles[0].radius, 0.8 / std::sqrt(2.0) + 0.1, 1e-12);
  EXPECT_EQ(circles[0].center, Vec2(1, 1));
}

TEST(ObjectCircles, DoNotDependOnTheOrderOfObjects) {
  const std::vector<ObjectSpec> a = {at(1, 1), at(1.3, 1.1), at(2.5, 2), at(1.6, 1.3)};
  const std::vector<ObjectSpec> b = {a[3], a[2], a[1], a[0]};
  auto ca = merge_object_circles(a, 0.21);
  auto cb = merge_object_circles(b, 0.21);
  ASSERT_EQ(ca.size(), cb.size());
  auto by_x = [](const Circle& l, const Circle& r) { return l.center.x() < r.center.x(); };
  std::sort(ca.begin(), ca.end(), by_x);
  std::sort(cb.begin(), cb.end(), by_x);
  for (std::size_t i = 0; i < ca.size(); ++i) {
    EXPECT_NEAR(ca[i].radius, cb[i].radius, 1e-12);
    EXPECT_NEAR((ca[i].center - cb[i].center).norm(), 0, 1e-12);
  }
}

}  // namespace
}  // namespace duo::core
