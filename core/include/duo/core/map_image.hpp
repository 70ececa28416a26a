#pragma once
// map_server-style occupancy images: PGM (P5 binary, P2 ASCII) and PNG, read into grey levels
// and thresholded into an occupancy grid.

#include <filesystem>
#include <stdexcept>
#include <string>
#include <vector>

#include "duo/core/grid.hpp"

namespace duo::core {

//! An image that cannot be used; what() says why (the caller adds the file and key).
class MapImageError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

//! Grey levels in [0, 1] (the channel mean over maxval; alpha ignored, as map_server does in
//! trinary mode), row-major with row 0 at the TOP of the picture.
struct GrayImage {
  int width{0};
  int height{0};
  std::vector<double> level;
  double at(int x, int y) const { return level[static_cast<std::size_t>(y) * width + x]; }
};

//! Largest image accepted, in pixels (2000 x 2000: a 100 m square at 5 cm).
inline constexpr long kMaxMapCells = 4'000'000;

//! PGM: P5 with maxval up to 65535 (two bytes, big-endian, above 255) or P2; comments allowed
//! in the header. Throws MapImageError naming what is wrong.
GrayImage parse_pgm(const std::string& bytes);
//! PNG of any colour type or bit depth, through libpng; a build without libpng throws
//! MapImageError saying so.
GrayImage parse_png(const std::string& bytes);
//! Picks the format by its magic bytes ("P5", "P2", "\x89PNG"); throws MapImageError.
GrayImage read_map_image(const std::filesystem::path& file);

//! Thresholds of map_server (trinary mode). p = (1 - level), or level when negate.
struct ImageThresholds {
  bool negate{false};
  double occupied_thresh{0.65};  // p > this: obstacle
  double free_thresh{0.196};     // p < this: free; between the two: unknown, an obstacle here
};

//! The grid of an image: cell (ix, iy) is pixel (ix, height - 1 - iy), since row 0 of the grid
//! is the bottom of the map. Unknown cells count as obstacles.
OccupancyGrid grid_from_image(const GrayImage& image, double resolution, const Vec2& origin,
                              const ImageThresholds& thresholds);

}  // namespace duo::core
