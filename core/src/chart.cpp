// Line charts with cairo: the axes, the series, the limit lines and the legend are drawn by
// one routine onto an SVG or a PNG surface, as plot.cpp does for maps.
#include "duo/core/chart.hpp"

#include <cairo.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>

#include "cairo_file.hpp"
#include "tick_step.hpp"

namespace duo::core {
namespace {

constexpr double kWidth = 980, kHeight = 440;
constexpr double kLeft = 80, kTop = 44, kBottom = 52, kLegendWidth = 270;
constexpr double kRight = kWidth - kLegendWidth - 16;  // right edge of the plot area

struct Range {
  double lo{std::numeric_limits<double>::infinity()};
  double hi{-std::numeric_limits<double>::infinity()};
  void add(double v) {
    lo = std::min(lo, v);
    hi = std::max(hi, v);
  }
  bool empty() const { return lo > hi; }
};

std::string number(double v) {
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%g", v);
  return buffer;
}

struct Axes {
  Range t, v;
  double x(double tt) const { return kLeft + (tt - t.lo) / (t.hi - t.lo) * (kRight - kLeft); }
  double y(double vv) const {
    return kHeight - kBottom - (vv - v.lo) / (v.hi - v.lo) * (kHeight - kTop - kBottom);
  }
};

Axes axes_of(const TimeChart& c) {
  Axes a;
  for (const ChartSeries& s : c.series) {
    for (const double t : s.t) a.t.add(t);
    for (const double v : s.value) a.v.add(v);
  }
  for (const ChartLimit& l : c.limits) a.v.add(l.value);
  if (a.t.empty()) a.t = {0, 1};
  if (a.v.empty()) a.v = {0, 1};
  if (c.y_from_zero) a.v.lo = std::min(0.0, a.v.lo);
  if (a.t.hi - a.t.lo < 1e-9) a.t.hi = a.t.lo + 1;
  if (a.v.hi - a.v.lo < 1e-9) {  // a constant: a unit band round it, not a band of 1e-9
    const bool from_zero = c.y_from_zero && a.v.lo >= 0;
    a.v.lo -= from_zero ? 0.0 : 0.5;
    a.v.hi += from_zero ? 1.0 : 0.5;
  }
  const double span = a.v.hi - a.v.lo;
  a.v.hi += 0.06 * span;
  if (!c.y_from_zero || a.v.lo < 0) a.v.lo -= 0.06 * span;
  return a;
}

void set(cairo_t* cr, const ChartColour& c) { cairo_set_source_rgb(cr, c.r, c.g, c.b); }

void draw_axes(cairo_t* cr, const TimeChart& c, const Axes& a) {
  cairo_set_source_rgb(cr, 0.2, 0.2, 0.2);
  cairo_set_line_width(cr, 1);
  cairo_set_font_size(cr, 11);
  const double ts = internal::nice_step(a.t.hi - a.t.lo, 8);
  for (double t = std::ceil(a.t.lo / ts) * ts; t <= a.t.hi + 1e-9; t += ts) {
    cairo_move_to(cr, a.x(t), a.y(a.v.lo));
    cairo_line_to(cr, a.x(t), a.y(a.v.lo) + 4);
    cairo_move_to(cr, a.x(t) - 8, a.y(a.v.lo) + 16);
    cairo_show_text(cr, number(t).c_str());
  }
  const double vs = internal::nice_step(a.v.hi - a.v.lo, 6);
  for (double v = std::ceil(a.v.lo / vs) * vs; v <= a.v.hi + 1e-12; v += vs) {
    const double shown = std::abs(v) < 1e-12 ? 0.0 : v;  // no "-0"
    cairo_move_to(cr, kLeft - 4, a.y(v));
    cairo_line_to(cr, kLeft, a.y(v));
    cairo_move_to(cr, 8, a.y(v) + 4);
    cairo_show_text(cr, number(shown).c_str());
  }
  cairo_stroke(cr);
  cairo_rectangle(cr, kLeft, kTop, kRight - kLeft, kHeight - kTop - kBottom);
  cairo_stroke(cr);
  if (a.v.lo < 0 && a.v.hi > 0) {  // the zero line
    cairo_set_source_rgb(cr, 0.8, 0.8, 0.8);
    cairo_move_to(cr, kLeft, a.y(0));
    cairo_line_to(cr, kRight, a.y(0));
    cairo_stroke(cr);
  }
  cairo_set_source_rgb(cr, 0.1, 0.1, 0.1);
  cairo_set_font_size(cr, 12);
  cairo_move_to(cr, (kLeft + kRight) / 2 - 40, kHeight - 12);
  cairo_show_text(cr, c.x_label.c_str());
  cairo_move_to(cr, 8, kTop - 8);
  cairo_show_text(cr, c.y_label.c_str());
}

void draw_data(cairo_t* cr, const TimeChart& c, const Axes& a) {
  cairo_save(cr);
  cairo_rectangle(cr, kLeft, kTop, kRight - kLeft, kHeight - kTop - kBottom);
  cairo_clip(cr);
  for (const ChartLimit& l : c.limits) {
    set(cr, l.colour);
    cairo_set_line_width(cr, 1.2);
    const double dash[] = {6, 4};
    cairo_set_dash(cr, dash, 2, 0);
    cairo_move_to(cr, kLeft, a.y(l.value));
    cairo_line_to(cr, kRight, a.y(l.value));
    cairo_stroke(cr);
  }
  for (const ChartMarker& m : c.markers) {
    if (m.t < a.t.lo || m.t > a.t.hi) continue;
    set(cr, m.colour);
    cairo_set_line_width(cr, 1);
    const double dash[] = {2, 3};
    cairo_set_dash(cr, dash, 2, 0);
    cairo_move_to(cr, a.x(m.t), kTop);
    cairo_line_to(cr, a.x(m.t), kHeight - kBottom);
    cairo_stroke(cr);
    cairo_set_dash(cr, nullptr, 0, 0);
    cairo_set_font_size(cr, 10);
    cairo_move_to(cr, a.x(m.t) + 3, kTop + 11);
    cairo_show_text(cr, m.label.c_str());
  }
  for (const ChartSeries& s : c.series) {
    if (s.t.empty()) continue;
    set(cr, s.colour);
    cairo_set_line_width(cr, 1.3);
    const double dash[] = {3, 3};
    cairo_set_dash(cr, dash, s.dashed ? 2 : 0, 0);
    cairo_move_to(cr, a.x(s.t[0]), a.y(s.value[0]));
    for (std::size_t k = 1; k < s.t.size(); ++k) cairo_line_to(cr, a.x(s.t[k]), a.y(s.value[k]));
    cairo_stroke(cr);
  }
  cairo_restore(cr);
}

void draw_legend(cairo_t* cr, const TimeChart& c) {
  cairo_set_font_size(cr, 12);
  double y = kTop + 12;
  const auto entry = [&](const std::string& name, const ChartColour& colour, bool dashed) {
    set(cr, colour);
    cairo_set_line_width(cr, 2);
    const double dash[] = {5, 3};
    cairo_set_dash(cr, dash, dashed ? 2 : 0, 0);
    cairo_move_to(cr, kRight + 16, y - 4);
    cairo_line_to(cr, kRight + 40, y - 4);
    cairo_stroke(cr);
    cairo_set_dash(cr, nullptr, 0, 0);
    cairo_set_source_rgb(cr, 0.1, 0.1, 0.1);
    cairo_move_to(cr, kRight + 46, y);
    cairo_show_text(cr, name.c_str());
    y += 18;
  };
  for (const ChartSeries& s : c.series) entry(s.name, s.colour, s.dashed);
  for (const ChartLimit& l : c.limits) {
    if (!l.name.empty()) entry(l.name, l.colour, true);
  }
  if (!c.markers.empty() && !c.markers_name.empty()) {
    entry(c.markers_name, c.markers.front().colour, true);
  }
}

void validate(const TimeChart& c) {
  for (const ChartSeries& s : c.series) {
    if (s.t.size() != s.value.size()) {
      throw PlotError("chart series '" + s.name + "': " + std::to_string(s.t.size()) +
                      " times but " + std::to_string(s.value.size()) + " values");
    }
    for (std::size_t k = 0; k < s.t.size(); ++k) {
      if (!std::isfinite(s.t[k]) || !std::isfinite(s.value[k]))
        throw PlotError("chart series '" + s.name + "': point " + std::to_string(k) +
                        " is not finite");
    }
  }
  for (const ChartLimit& l : c.limits) {
    if (!std::isfinite(l.value)) throw PlotError("chart limit '" + l.name + "' is not finite");
  }
  for (const ChartMarker& m : c.markers) {
    if (!std::isfinite(m.t)) throw PlotError("chart marker '" + m.label + "' is not finite");
  }
}

}  // namespace

void plot_time_chart(const TimeChart& chart, const std::filesystem::path& out) {
  validate(chart);
  internal::draw_to_file(out, kWidth, kHeight, [&](cairo_t* cr) {
    cairo_set_source_rgb(cr, 1, 1, 1);
    cairo_paint(cr);
    const Axes axes = axes_of(chart);
    draw_axes(cr, chart, axes);
    draw_data(cr, chart, axes);
    draw_legend(cr, chart);
    cairo_set_source_rgb(cr, 0, 0, 0);
    cairo_set_font_size(cr, 14);
    cairo_move_to(cr, kLeft, 24);
    cairo_show_text(cr, chart.title.c_str());
  });
}

}  // namespace duo::core
