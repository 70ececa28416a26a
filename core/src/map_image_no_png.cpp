// A build without libpng (a robot-only build that did not find it, docs/deploy.md) reads PGM
// maps only, and says so by name rather than calling a PNG unreadable.
#include "map_image_png.hpp"

namespace duo::core {

GrayImage parse_png(const std::string& /*bytes*/) {
  throw MapImageError(
      "is a PNG image, and this build reads PGM maps only (built without libpng): convert it "
      "with `convert map.png map.pgm` or rebuild with libpng-dev installed");
}

}  // namespace duo::core
