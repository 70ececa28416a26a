// The map image readers (PGM P5/P2, PNG) and map_server's thresholds.
#include <gtest/gtest.h>
#include <png.h>

#include <string>
#include <vector>

#include "duo/core/map_image.hpp"

namespace duo::core {
namespace {

std::string png_bytes(int w, int h, png_uint_32 format, const std::vector<unsigned char>& px) {
  png_image image{};
  image.version = PNG_IMAGE_VERSION;
  image.width = w;
  image.height = h;
  image.format = format;
  png_alloc_size_t size = 0;
  EXPECT_TRUE(png_image_write_to_memory(&image, nullptr, &size, 0, px.data(), 0, nullptr));
  std::string out(size, '\0');
  EXPECT_TRUE(png_image_write_to_memory(&image, out.data(), &size, 0, px.data(), 0, nullptr));
  out.resize(size);
  return out;
}

TEST(MapImage, ReadsBinaryPgmWithComments) {
  const std::string pgm = std::string("P5\n# a comment\n3 2\n# another\n255\n") +
                          std::string("\x00\x7f\xff\xfe\x01\x80", 6);
  const GrayImage img = parse_pgm(pgm);
  ASSERT_EQ(img.width, 3);
  ASSERT_EQ(img.height, 2);
  EXPECT_DOUBLE_EQ(img.at(0, 0), 0.0);
  EXPECT_DOUBLE_EQ(img.at(2, 0), 1.0);
  EXPECT_DOUBLE_EQ(img.at(1, 1), 1.0 / 255.0);
}

TEST(MapImage, ReadsSixteenBitPgmBigEndian) {
  const std::string pgm = std::string("P5 2 1 65535\n") + std::string("\x00\x00\xff\xff", 4);
  const GrayImage img = parse_pgm(pgm);
  EXPECT_DOUBLE_EQ(img.at(0, 0), 0.0);
  EXPECT_DOUBLE_EQ(img.at(1, 0), 1.0);
}

TEST(MapImage, ReadsAsciiPgm) {
  const GrayImage img = parse_pgm("P2\n2 2\n# max\n10\n0 5\n10 # end\n 2\n");
  EXPECT_DOUBLE_EQ(img.at(1, 0), 0.5);
  EXPECT_DOUBLE_EQ(img.at(0, 1), 1.0);
  EXPECT_DOUBLE_EQ(img.at(1, 1), 0.2);
}

TEST(MapImage, RefusesBrokenPgms) {
  EXPECT_THROW(parse_pgm("P5\n3 2\n255\n\x01\x02"), MapImageError);      // truncated
  EXPECT_THROW(parse_pgm("P5\n0 2\n255\n"), MapImageError);              // zero width
  EXPECT_THROW(parse_pgm("P5\n1 1\n70000\n\x01\x02"), MapImageError);    // maxval
  EXPECT_THROW(parse_pgm("P2\n2 1\n10\n3 11\n"), MapImageError);         // above maxval
  EXPECT_THROW(parse_pgm("P2\n2 1\n10\n3"), MapImageError);              // missing pixel
  EXPECT_THROW(parse_pgm("P5\n99999 99999\n255\n"), MapImageError);      // too large
  EXPECT_THROW(parse_pgm("P6\n1 1\n255\n\x01\x01\x01"), MapImageError);  // colour PPM
  try {
    parse_pgm("P5\n3 2\n255\n\x01\x02");
  } catch (const MapImageError& e) {
    EXPECT_NE(std::string(e.what()).find("truncated"), std::string::npos) << e.what();
  }
}

TEST(MapImage, ReadsGreyAndColourPng) {
  const GrayImage grey = parse_png(png_bytes(2, 1, PNG_FORMAT_GRAY, {0, 255}));
  ASSERT_EQ(grey.width, 2);
  EXPECT_DOUBLE_EQ(grey.at(0, 0), 0.0);
  EXPECT_DOUBLE_EQ(grey.at(1, 0), 1.0);
  // map_server takes the mean of the colour channels.
  const GrayImage colour = parse_png(png_bytes(1, 1, PNG_FORMAT_RGB, {255, 0, 0}));
  EXPECT_NEAR(colour.at(0, 0), 1.0 / 3.0, 1e-12);
}

TEST(MapImage, RefusesWhatIsNotAPng) {
  EXPECT_THROW(parse_png("\x89PNG\r\n\x1a\nnot really"), MapImageError);
  EXPECT_THROW(read_map_image("/nonexistent/map.pgm"), MapImageError);
}

TEST(MapImage, ThresholdsAsMapServerWithTheTopRowAtTheTop) {
  // Levels: white (free), black (occupied), mid grey (unknown -> obstacle) in the top row;
  // the bottom row is white.
  GrayImage img{3, 2, {1.0, 0.0, 0.5, 1.0, 1.0, 1.0}};
  const OccupancyGrid g = grid_from_image(img, 0.1, Vec2(1, 2), ImageThresholds{});
  EXPECT_EQ(g.origin(), Vec2(1, 2));
  EXPECT_FALSE(g.occupied(0, 1));
  EXPECT_TRUE(g.occupied(1, 1));
  EXPECT_TRUE(g.occupied(2, 1)) << "unknown counts as an obstacle";
  EXPECT_FALSE(g.occupied(0, 0));
  EXPECT_FALSE(g.occupied(2, 0));
  ImageThresholds negate;
  negate.negate = true;
  const OccupancyGrid n = grid_from_image(img, 0.1, Vec2(0, 0), negate);
  EXPECT_TRUE(n.occupied(0, 1));
  EXPECT_FALSE(n.occupied(1, 1));
}

}  // namespace
}  // namespace duo::core
