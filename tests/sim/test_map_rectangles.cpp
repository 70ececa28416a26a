#include <gtest/gtest.h>

#include <random>

#include "duo/sim/map_rectangles.hpp"

namespace duo::sim {
namespace {

TEST(MapRectanglesTest, OneBoxBecomesOneRectangle) {
  core::OccupancyGrid grid(40, 30, 0.05);
  grid.paint_box({1.0, 0.75}, {0.4, 0.6});
  const auto rects = merge_occupied_cells(grid);
  ASSERT_EQ(rects.size(), 1u);
  EXPECT_EQ(rects[0].width, 8);
  EXPECT_EQ(rects[0].height, 12);
}

TEST(MapRectanglesTest, EmptyGridHasNoRectangles) {
  EXPECT_TRUE(merge_occupied_cells(core::OccupancyGrid(10, 10, 0.1)).empty());
}

TEST(MapRectanglesTest, AnLShapeNeedsTwo) {
  core::OccupancyGrid grid(10, 10, 0.1);
  for (int y = 0; y < 5; ++y) grid.set_occupied(2, y, true);
  for (int x = 2; x < 8; ++x) grid.set_occupied(x, 0, true);
  EXPECT_EQ(merge_occupied_cells(grid).size(), 2u);
}

// Seeded random grids: the rectangles cover every occupied cell exactly once, no free cell.
TEST(MapRectanglesTest, RandomGridsAreCoveredExactlyOnce) {
  std::mt19937 rng{7};
  std::bernoulli_distribution occupied(0.3);
  for (int trial = 0; trial < 50; ++trial) {
    core::OccupancyGrid grid(23, 17, 0.05);
    for (int y = 0; y < 17; ++y) {
      for (int x = 0; x < 23; ++x) grid.set_occupied(x, y, occupied(rng));
    }
    std::vector<int> cover(23 * 17, 0);
    for (const CellRect& r : merge_occupied_cells(grid)) {
      for (int y = r.y0; y < r.y0 + r.height; ++y) {
        for (int x = r.x0; x < r.x0 + r.width; ++x) ++cover[y * 23 + x];
      }
    }
    for (int y = 0; y < 17; ++y) {
      for (int x = 0; x < 23; ++x) {
        ASSERT_EQ(cover[y * 23 + x], grid.occupied(x, y) ? 1 : 0) << x << "," << y;
      }
    }
  }
}

}  // namespace
}  // namespace duo::sim
