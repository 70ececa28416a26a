#pragma once
// One picture file from one cairo drawing routine: SVG or PNG by the file's extension (any
// case), the same checks and errors for every plot of core_io (plot.cpp, chart.cpp).

#include <cairo.h>

#include <filesystem>
#include <functional>

namespace duo::core::internal {

//! Throws PlotError unless `out` ends in .svg or .png (any case); true for SVG.
bool is_svg(const std::filesystem::path& out);

//! Creates a `width` x `height` surface for `out`, runs `draw` on it and writes the file.
//! Throws PlotError naming the file (an unknown extension, a failed drawing, no write).
void draw_to_file(const std::filesystem::path& out, double width, double height,
                  const std::function<void(cairo_t*)>& draw);

}  // namespace duo::core::internal
