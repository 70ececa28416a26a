#include <gtest/gtest.h>

#include "duo/sim/polygon.hpp"

namespace duo::sim {
namespace {

TEST(PolygonTest, InsideAndOutsideASquare) {
  const std::vector<core::Vec2> sq{{0, 0}, {1, 0}, {1, 1}, {0, 1}};
  EXPECT_TRUE(point_in_polygon(sq, {0.5, 0.5}));
  EXPECT_FALSE(point_in_polygon(sq, {1.5, 0.5}));
  EXPECT_FALSE(point_in_polygon(sq, {0.5, -0.1}));
}

TEST(PolygonTest, AUShapedNetHoldsWhatIsInItsPocketOnly) {
  // A net sagging behind two anchors at (0, 1) and (0, -1): a U opening towards +x.
  const std::vector<core::Vec2> u{{0, 1}, {-1, 1}, {-1, -1}, {0, -1}};
  EXPECT_TRUE(point_in_polygon(u, {-0.5, 0.0}));
  EXPECT_FALSE(point_in_polygon(u, {0.5, 0.0}));  // ahead of the anchors' chord
}

TEST(PolygonTest, ConcavePocket) {
  const std::vector<core::Vec2> c{{0, 0}, {3, 0}, {3, 3}, {2, 3}, {2, 1}, {1, 1}, {1, 3}, {0, 3}};
  EXPECT_TRUE(point_in_polygon(c, {0.5, 2.0}));
  EXPECT_FALSE(point_in_polygon(c, {1.5, 2.0}));
  EXPECT_TRUE(point_in_polygon(c, {1.5, 0.5}));
}

TEST(PolygonTest, DegenerateRingsHoldNothing) {
  EXPECT_FALSE(point_in_polygon({}, {0, 0}));
  EXPECT_FALSE(point_in_polygon({{0, 0}, {1, 1}}, {0.5, 0.5}));
}

}  // namespace
}  // namespace duo::sim
