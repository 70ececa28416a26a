// PNG map images through libpng's simplified API (map_server reads the mean of the channels).
#include "map_image_png.hpp"

#include <png.h>

#include <vector>

namespace duo::core {

GrayImage parse_png(const std::string& bytes) {
  png_image png{};
  png.version = PNG_IMAGE_VERSION;
  if (!png_image_begin_read_from_memory(&png, bytes.data(), bytes.size())) {
    const std::string why = png.message;
    png_image_free(&png);
    throw MapImageError("not a readable PNG image: " + why);
  }
  try {
    check_map_dimensions(png.width, png.height);
  } catch (...) {
    png_image_free(&png);
    throw;
  }
  png.format = PNG_FORMAT_RGBA;  // 8 bits per channel, whatever the file holds
  std::vector<unsigned char> rgba(PNG_IMAGE_SIZE(png));
  if (!png_image_finish_read(&png, nullptr, rgba.data(), 0, nullptr)) {
    const std::string why = png.message;
    png_image_free(&png);
    throw MapImageError("PNG image data cannot be decoded: " + why);
  }
  GrayImage image{static_cast<int>(png.width), static_cast<int>(png.height), {}};
  const std::size_t count = static_cast<std::size_t>(image.width) * image.height;
  image.level.resize(count);
  for (std::size_t i = 0; i < count; ++i) {
    const unsigned char* px = &rgba[4 * i];
    image.level[i] = (px[0] + px[1] + px[2]) / (3.0 * 255.0);  // map_server: channel mean
  }
  png_image_free(&png);
  return image;
}

}  // namespace duo::core
