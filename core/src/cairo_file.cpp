#include "cairo_file.hpp"

#include <cairo-svg.h>

#include <algorithm>
#include <cctype>
#include <memory>
#include <string>

#include "duo/core/plot.hpp"

namespace duo::core::internal {
namespace {

void check(cairo_status_t status, const std::string& what) {
  if (status != CAIRO_STATUS_SUCCESS) throw PlotError(what + ": " + cairo_status_to_string(status));
}

}  // namespace

bool is_svg(const std::filesystem::path& out) {
  std::string ext = out.extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(),
                 [](unsigned char c) { return std::tolower(c); });
  if (ext != ".svg" && ext != ".png") {
    throw PlotError("cannot tell the format from '" + out.filename().string() +
                    "': use .svg or .png");
  }
  return ext == ".svg";
}

void draw_to_file(const std::filesystem::path& out, double width, double height,
                  const std::function<void(cairo_t*)>& draw) {
  const bool svg = is_svg(out);
  using Surface = std::unique_ptr<cairo_surface_t, decltype(&cairo_surface_destroy)>;
  using Context = std::unique_ptr<cairo_t, decltype(&cairo_destroy)>;
  Surface surface(svg ? cairo_svg_surface_create(out.c_str(), width, height)
                      : cairo_image_surface_create(CAIRO_FORMAT_ARGB32, static_cast<int>(width),
                                                   static_cast<int>(height)),
                  &cairo_surface_destroy);
  check(cairo_surface_status(surface.get()), "cannot create " + out.string());
  {
    Context cr(cairo_create(surface.get()), &cairo_destroy);
    draw(cr.get());
    check(cairo_status(cr.get()), "drawing failed");
  }
  if (!svg) {
    check(cairo_surface_write_to_png(surface.get(), out.c_str()), "cannot write " + out.string());
  }
  cairo_surface_finish(surface.get());
  check(cairo_surface_status(surface.get()), "cannot write " + out.string());
}

}  // namespace duo::core::internal
