#include "duo/mission/error_plot.hpp"

#include <cairo.h>
#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <memory>
#include <stdexcept>

#include "duo/common/input.hpp"

namespace duo::mission {
namespace {

constexpr int kWidth = 900, kHeight = 420;
constexpr double kLeftMargin = 70, kRightMargin = 20, kTop = 40, kBottom = 50;

struct Axes {
  double t_max, e_max;
  double x(double t) const {
    return kLeftMargin + t / t_max * (kWidth - kLeftMargin - kRightMargin);
  }
  double y(double e) const { return kHeight - kBottom - e / e_max * (kHeight - kTop - kBottom); }
};

// A round step for about `ticks` ticks over [0, span].
double tick_step(double span, int ticks) {
  const double raw = span / ticks;
  const double magnitude = std::pow(10.0, std::floor(std::log10(raw)));
  for (const double m : {1.0, 2.0, 5.0, 10.0}) {
    if (m * magnitude >= raw) return m * magnitude;
  }
  return 10 * magnitude;
}

void draw_axes(cairo_t* cr, const Axes& a) {
  cairo_set_source_rgb(cr, 0.2, 0.2, 0.2);
  cairo_set_line_width(cr, 1);
  cairo_set_font_size(cr, 11);
  const double t_step = tick_step(a.t_max, 8);
  for (double t = 0; t <= a.t_max + 1e-9; t += t_step) {
    cairo_move_to(cr, a.x(t), a.y(0));
    cairo_line_to(cr, a.x(t), a.y(0) + 4);
    cairo_move_to(cr, a.x(t) - 8, a.y(0) + 16);
    cairo_show_text(cr, fmt::format("{:g}", t).c_str());
  }
  const double e_step = tick_step(a.e_max, 5);
  for (double e = 0; e <= a.e_max + 1e-12; e += e_step) {
    cairo_move_to(cr, a.x(0) - 4, a.y(e));
    cairo_line_to(cr, a.x(0), a.y(e));
    cairo_move_to(cr, 8, a.y(e) + 4);
    cairo_show_text(cr, fmt::format("{:.3f}", e).c_str());
  }
  cairo_stroke(cr);
  cairo_rectangle(cr, a.x(0), a.y(a.e_max), a.x(a.t_max) - a.x(0), a.y(0) - a.y(a.e_max));
  cairo_stroke(cr);
  cairo_move_to(cr, a.x(a.t_max / 2) - 40, kHeight - 12);
  cairo_show_text(cr, "plan time [s]");
  cairo_move_to(cr, 8, kTop - 8);
  cairo_show_text(cr, "error [m]");
}

void draw_series(cairo_t* cr, const Axes& a, const RobotTrack& track, double r, double g,
                 double b) {
  if (track.errors.empty()) return;
  cairo_set_source_rgb(cr, r, g, b);
  cairo_set_line_width(cr, 1.5);
  cairo_move_to(cr, a.x(track.errors.front().t), a.y(track.errors.front().error));
  for (const auto& s : track.errors) cairo_line_to(cr, a.x(s.t), a.y(s.error));
  cairo_stroke(cr);
}

void draw_legend(cairo_t* cr, const RobotTrack& left, const RobotTrack& right) {
  cairo_set_font_size(cr, 12);
  const auto entry = [&](double y, const char* name, const RobotTrack& t, double r, double g,
                         double b) {
    cairo_set_source_rgb(cr, r, g, b);
    cairo_rectangle(cr, kWidth - 290, y - 8, 14, 8);
    cairo_fill(cr);
    cairo_set_source_rgb(cr, 0.1, 0.1, 0.1);
    cairo_move_to(cr, kWidth - 270, y);
    cairo_show_text(
        cr, fmt::format("{}: rms {:.3f} m, max {:.3f} m", name, t.summary.rms_m, t.summary.max_m)
                .c_str());
  };
  entry(kTop + 16, "left", left, 0.12, 0.38, 0.80);
  entry(kTop + 32, "right", right, 0.85, 0.25, 0.15);
}

}  // namespace

void plot_tracking_error(const RobotTrack& left, const RobotTrack& right,
                         const std::filesystem::path& out, const std::string& title) {
  double t_max = 1, e_max = 0.01;
  for (const RobotTrack* t : {&left, &right}) {
    for (const auto& s : t->errors) {
      t_max = std::max(t_max, s.t);
      e_max = std::max(e_max, s.error);
    }
  }
  const Axes axes{t_max, e_max * 1.1};
  std::unique_ptr<cairo_surface_t, decltype(&cairo_surface_destroy)> surface(
      cairo_image_surface_create(CAIRO_FORMAT_RGB24, kWidth, kHeight), cairo_surface_destroy);
  std::unique_ptr<cairo_t, decltype(&cairo_destroy)> cr(cairo_create(surface.get()), cairo_destroy);
  cairo_set_source_rgb(cr.get(), 1, 1, 1);
  cairo_paint(cr.get());
  draw_axes(cr.get(), axes);
  draw_series(cr.get(), axes, left, 0.12, 0.38, 0.80);
  draw_series(cr.get(), axes, right, 0.85, 0.25, 0.15);
  draw_legend(cr.get(), left, right);
  cairo_set_source_rgb(cr.get(), 0, 0, 0);
  cairo_set_font_size(cr.get(), 14);
  cairo_move_to(cr.get(), kLeftMargin, 22);
  cairo_show_text(cr.get(), title.c_str());
  cairo_surface_flush(surface.get());
  if (cairo_surface_write_to_png(surface.get(), out.c_str()) != CAIRO_STATUS_SUCCESS) {
    throw std::runtime_error(input::path_message(out, "cannot write the tracking-error plot"));
  }
}

}  // namespace duo::mission
