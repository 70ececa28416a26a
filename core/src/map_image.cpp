#include "duo/core/map_image.hpp"

#include <cctype>
#include <fstream>
#include <sstream>

#include "duo/common/input.hpp"
#include "map_image_png.hpp"

namespace duo::core {

void check_map_dimensions(long width, long height) {
  if (width <= 0 || height <= 0) {
    throw MapImageError("image size must be positive, got " + std::to_string(width) + " x " +
                        std::to_string(height));
  }
  if (width > kMaxMapCells || height > kMaxMapCells || width * height > kMaxMapCells) {
    throw MapImageError("image is " + std::to_string(width) + " x " + std::to_string(height) +
                        " pixels, more than the " + std::to_string(kMaxMapCells) +
                        " cells a map may have");
  }
}

namespace {

// Reads the whitespace- and comment-separated tokens of a PGM header.
class PgmHeader {
 public:
  explicit PgmHeader(const std::string& bytes) : bytes_(bytes) {}

  long number(const char* what) {
    skip_space_and_comments();
    long value = 0;
    int digits = 0;
    while (pos_ < bytes_.size() && std::isdigit(static_cast<unsigned char>(bytes_[pos_]))) {
      if (value > 100'000'000) throw MapImageError(std::string("PGM ") + what + " is too large");
      value = value * 10 + (bytes_[pos_++] - '0');
      ++digits;
    }
    if (digits == 0) {
      throw MapImageError(std::string("PGM header: expected the ") + what +
                          (pos_ < bytes_.size() ? "" : ", found the end of the file"));
    }
    return value;
  }
  std::size_t pos() const { return pos_; }
  void skip_one_whitespace() {
    if (pos_ >= bytes_.size() || !std::isspace(static_cast<unsigned char>(bytes_[pos_]))) {
      throw MapImageError("PGM header: expected whitespace after maxval");
    }
    ++pos_;
  }
  void skip_space_and_comments() {
    while (pos_ < bytes_.size()) {
      const char c = bytes_[pos_];
      if (c == '#') {
        while (pos_ < bytes_.size() && bytes_[pos_] != '\n' && bytes_[pos_] != '\r') ++pos_;
      } else if (std::isspace(static_cast<unsigned char>(c))) {
        ++pos_;
      } else {
        return;
      }
    }
  }
  void seek(std::size_t p) { pos_ = p; }

 private:
  const std::string& bytes_;
  std::size_t pos_{2};  // after the magic number
};

}  // namespace

GrayImage parse_pgm(const std::string& bytes) {
  if (bytes.size() < 2 || bytes[0] != 'P' || (bytes[1] != '5' && bytes[1] != '2')) {
    throw MapImageError("not a PGM image (expected P5 or P2)");
  }
  const bool binary = bytes[1] == '5';
  PgmHeader header(bytes);
  const long width = header.number("width");
  const long height = header.number("height");
  const long maxval = header.number("maxval");
  check_map_dimensions(width, height);
  if (maxval < 1 || maxval > 65535) {
    throw MapImageError("PGM maxval must be 1..65535, got " + std::to_string(maxval));
  }
  GrayImage image{static_cast<int>(width), static_cast<int>(height), {}};
  const std::size_t count = static_cast<std::size_t>(width) * static_cast<std::size_t>(height);
  image.level.resize(count);
  const double scale = 1.0 / static_cast<double>(maxval);
  if (binary) {
    header.skip_one_whitespace();
    const std::size_t bytes_per_pixel = maxval > 255 ? 2 : 1;
    const std::size_t need = count * bytes_per_pixel;
    const std::size_t have = bytes.size() - header.pos();
    if (have < need) {
      throw MapImageError("PGM pixel data is truncated: expected " + std::to_string(need) +
                          " bytes, found " + std::to_string(have));
    }
    const auto* data = reinterpret_cast<const unsigned char*>(bytes.data() + header.pos());
    for (std::size_t i = 0; i < count; ++i) {
      const long v = bytes_per_pixel == 2 ? (long(data[2 * i]) << 8) | data[2 * i + 1] : data[i];
      if (v > maxval) {
        throw MapImageError("PGM pixel " + std::to_string(i) + " is " + std::to_string(v) +
                            ", above maxval " + std::to_string(maxval));
      }
      image.level[i] = v * scale;
    }
  } else {
    for (std::size_t i = 0; i < count; ++i) {
      const long v = header.number("next pixel value");
      if (v > maxval) {
        throw MapImageError("PGM pixel " + std::to_string(i) + " is " + std::to_string(v) +
                            ", above maxval " + std::to_string(maxval));
      }
      image.level[i] = v * scale;
    }
  }
  return image;
}

GrayImage read_map_image(const std::filesystem::path& file) {
  if (const std::string why = input::file_problem(file); !why.empty()) throw MapImageError(why);
  std::error_code ec;
  const auto size = std::filesystem::file_size(file, ec);
  if (ec) throw MapImageError("cannot be read: " + ec.message());
  if (size > 64u * 1024u * 1024u) throw MapImageError("is larger than 64 MiB");
  std::ifstream in(file, std::ios::binary);
  if (!in) throw MapImageError("cannot be opened");
  std::ostringstream ss;
  ss << in.rdbuf();
  const std::string bytes = ss.str();
  if (bytes.size() >= 2 && bytes[0] == 'P' && (bytes[1] == '5' || bytes[1] == '2')) {
    return parse_pgm(bytes);
  }
  if (bytes.size() >= 8 && bytes.compare(0, 4, "\x89PNG") == 0) return parse_png(bytes);
  throw MapImageError("is neither a PGM (P5, P2) nor a PNG image");
}

OccupancyGrid grid_from_image(const GrayImage& image, double resolution, const Vec2& origin,
                              const ImageThresholds& thresholds) {
  OccupancyGrid grid(image.width, image.height, resolution, origin);
  for (int y = 0; y < image.height; ++y) {
    const int iy = image.height - 1 - y;
    for (int x = 0; x < image.width; ++x) {
      const double v = image.at(x, y);
      const double p = thresholds.negate ? v : 1.0 - v;
      const bool free = p < thresholds.free_thresh && !(p > thresholds.occupied_thresh);
      grid.set_occupied(x, iy, !free);  // occupied, or unknown: both are obstacles
    }
  }
  return grid;
}

}  // namespace duo::core
