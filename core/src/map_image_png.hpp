#pragma once
// What map_image.cpp shares with its PNG half, parse_png: map_image_png.cpp with libpng,
// map_image_no_png.cpp without.

#include <string>

#include "duo/core/map_image.hpp"

namespace duo::core {

//! Refuses an image too large or empty for a map (MapImageError naming its size).
void check_map_dimensions(long width, long height);

}  // namespace duo::core
