// Fuzzes the map image readers (PGM P5/P2 and PNG): an image or one MapImageError.
#include <cstdint>
#include <cstdlib>
#include <string>

#include "duo/core/map_image.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string bytes(reinterpret_cast<const char*>(data), size);
  try {
    const bool png = size >= 4 && bytes.compare(0, 4, "\x89PNG") == 0;
    const duo::core::GrayImage image =
        png ? duo::core::parse_png(bytes) : duo::core::parse_pgm(bytes);
    if (image.width <= 0 || image.height <= 0 ||
        image.level.size() != static_cast<std::size_t>(image.width) * image.height) {
      std::abort();
    }
    for (double v : image.level) {
      if (!(v >= 0 && v <= 1)) std::abort();
    }
    const auto grid = duo::core::grid_from_image(image, 0.05, {0, 0}, {});
    if (grid.width() != image.width) std::abort();
  } catch (const duo::core::MapImageError&) {
  }
  return 0;
}
