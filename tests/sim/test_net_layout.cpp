#include <gtest/gtest.h>

#include <cmath>

#include "duo/sim/net_layout.hpp"

namespace duo::sim {
namespace {

void expect_chain(const std::vector<core::Vec2>& p, const core::Vec2& a, const core::Vec2& b,
                  int links, double l) {
  ASSERT_EQ(p.size(), static_cast<std::size_t>(links + 1));
  EXPECT_NEAR((p.front() - a).norm(), 0.0, 1e-12);
  EXPECT_NEAR((p.back() - b).norm(), 0.0, 1e-12);
  for (int k = 0; k < links; ++k) EXPECT_NEAR((p[k + 1] - p[k]).norm(), l, 1e-9) << k;
}

TEST(NetLayoutTest, FoldsAnEvenChainBehindTheAnchors) {
  const core::Vec2 a(0.0, 0.3), b(0.0, -0.3);
  const auto p = lay_out_net(a, b, core::Vec2(-1, 0), 14, 0.1);
  expect_chain(p, a, b, 14, 0.1);
  for (const auto& q : p) {
    EXPECT_LE(q.x(), 1e-12);         // behind (backward is -x)
    EXPECT_GE(q.x(), -0.1 - 1e-12);  // within one link
  }
}

TEST(NetLayoutTest, FoldsAnOddChain) {
  const core::Vec2 a(1.0, 1.0), b(1.5, 1.2);
  const auto p = lay_out_net(a, b, core::Vec2(1, -1), 15, 1.45 / 15);
  expect_chain(p, a, b, 15, 1.45 / 15);
}

TEST(NetLayoutTest, ATautChainIsStraight) {
  const core::Vec2 a(0.0, 0.0), b(1.0, 0.0);
  const auto p = lay_out_net(a, b, core::Vec2(0, -1), 10, 0.1);
  expect_chain(p, a, b, 10, 0.1);
  for (const auto& q : p) EXPECT_NEAR(q.y(), 0.0, 1e-6);
}

TEST(NetLayoutTest, RefusesAnchorsFartherApartThanTheNet) {
  EXPECT_THROW(lay_out_net({0, 0}, {1.2, 0}, {0, -1}, 10, 0.1), std::invalid_argument);
  EXPECT_THROW(lay_out_net({0, 0}, {0, 0}, {0, -1}, 10, 0.1), std::invalid_argument);
}

TEST(NetLayoutTest, LinkCountRoundsToTheNominalLink) {
  EXPECT_EQ(net_link_count(1.45, 0.1), 15);
  EXPECT_EQ(net_link_count(1.44, 0.1), 14);
  EXPECT_EQ(net_link_count(0.02, 0.1), 1);
  EXPECT_THROW(net_link_count(-1.0, 0.1), std::invalid_argument);
}

}  // namespace
}  // namespace duo::sim
