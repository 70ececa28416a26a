// Plots with cairo: one drawing routine, two surfaces (SVG or PNG by the file's extension).
#include "duo/core/plot.hpp"

#include <cairo.h>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <memory>
#include <sstream>

#include "cairo_file.hpp"
#include "duo/core/chart.hpp"
#include "tick_step.hpp"

namespace duo::core {
namespace {

constexpr double kMarginLeft = 64, kMarginBottom = 48, kMarginTop = 36, kLegendWidth = 200;
constexpr double kMaxSidePixels = 4000;  // large maps are drawn at a smaller scale
constexpr std::size_t kMaxTitle = 200;   // bytes: one line above the map

struct Rgb {
  double r, g, b;
};
constexpr Rgb kObstacle{0.30, 0.30, 0.32}, kFree{0.97, 0.97, 0.95}, kObject{0.85, 0.45, 0.05},
    kCircle{0.95, 0.60, 0.20}, kLeft{kLeftRobotColour.r, kLeftRobotColour.g, kLeftRobotColour.b},
    kRight{kRightRobotColour.r, kRightRobotColour.g, kRightRobotColour.b}, kChord{0.20, 0.60, 0.35},
    kInk{0.10, 0.10, 0.10}, kGrid{0.85, 0.85, 0.85}, kNet{0.35, 0.25, 0.55},
    kBad{0.85, 0.00, 0.85};  // failures: magenta, apart from both robots' colours

std::string fmt(double v, int precision) {
  std::ostringstream ss;
  ss.setf(std::ios::fixed);
  ss.precision(precision);
  ss << v;
  return ss.str();
}

// Map frame [m] to picture frame [px]: y up becomes y down.
class Frame {
 public:
  Frame(const OccupancyGrid& g, double ppm)
      : lo_(g.origin()), hi_(g.origin() + g.size_m()), ppm_(ppm) {}
  double x(double mx) const { return kMarginLeft + (mx - lo_.x()) * ppm_; }
  double y(double my) const { return kMarginTop + (hi_.y() - my) * ppm_; }
  double len(double metres) const { return metres * ppm_; }
  double map_width() const { return len(hi_.x() - lo_.x()); }
  double map_height() const { return len(hi_.y() - lo_.y()); }
  const Vec2& lo() const { return lo_; }
  const Vec2& hi() const { return hi_; }

 private:
  Vec2 lo_, hi_;
  double ppm_;
};

void set(cairo_t* cr, const Rgb& c, double alpha = 1.0) {
  cairo_set_source_rgba(cr, c.r, c.g, c.b, alpha);
}

void draw_free_space(cairo_t* cr, const Frame& f) {
  set(cr, kFree);
  cairo_rectangle(cr, f.x(f.lo().x()), f.y(f.hi().y()), f.map_width(), f.map_height());
  cairo_fill(cr);
}

void draw_obstacles(cairo_t* cr, const Frame& f, const OccupancyGrid& g) {
  // Obstacle cells, merged into runs along each row to keep SVGs small.
  set(cr, kObstacle);
  const double res = g.resolution();
  for (int iy = 0; iy < g.height(); ++iy) {
    int ix = 0;
    while (ix < g.width()) {
      if (!g.occupied(ix, iy)) {
        ++ix;
        continue;
      }
      const int start = ix;
      while (ix < g.width() && g.occupied(ix, iy)) ++ix;
      const double mx = g.origin().x() + start * res, my = g.origin().y() + (iy + 1) * res;
      cairo_rectangle(cr, f.x(mx), f.y(my), f.len((ix - start) * res), f.len(res));
    }
  }
  cairo_fill(cr);
}

void draw_axes(cairo_t* cr, const Frame& f) {
  cairo_set_font_size(cr, 11);
  const Vec2 lo = f.lo(), hi = f.hi();
  const double step = internal::nice_step(std::max(hi.x() - lo.x(), hi.y() - lo.y()), 10);
  const int decimals = step >= 1 ? 0 : step >= 0.1 ? 1 : 2;
  cairo_set_line_width(cr, 0.5);
  for (int axis = 0; axis < 2; ++axis) {
    const double a = axis == 0 ? lo.x() : lo.y(), b = axis == 0 ? hi.x() : hi.y();
    for (double v = std::ceil(a / step - 1e-9) * step; v <= b + 1e-9; v += step) {
      const std::string label = fmt(std::abs(v) < 1e-12 ? 0.0 : v, decimals);
      cairo_text_extents_t ext;
      cairo_text_extents(cr, label.c_str(), &ext);
      set(cr, kGrid);
      if (axis == 0) {
        cairo_move_to(cr, f.x(v), f.y(lo.y()));
        cairo_line_to(cr, f.x(v), f.y(hi.y()));
      } else {
        cairo_move_to(cr, f.x(lo.x()), f.y(v));
        cairo_line_to(cr, f.x(hi.x()), f.y(v));
      }
      cairo_stroke(cr);
      set(cr, kInk);
      if (axis == 0) {
        cairo_move_to(cr, f.x(v), f.y(lo.y()));
        cairo_line_to(cr, f.x(v), f.y(lo.y()) + 5);
        cairo_stroke(cr);
        cairo_move_to(cr, f.x(v) - ext.width / 2, f.y(lo.y()) + 18);
      } else {
        cairo_move_to(cr, f.x(lo.x()) - 5, f.y(v));
        cairo_line_to(cr, f.x(lo.x()), f.y(v));
        cairo_stroke(cr);
        cairo_move_to(cr, f.x(lo.x()) - 9 - ext.width, f.y(v) + ext.height / 2);
      }
      cairo_show_text(cr, label.c_str());
    }
  }
  set(cr, kInk);
  cairo_set_line_width(cr, 1.0);
  cairo_rectangle(cr, f.x(lo.x()), f.y(hi.y()), f.map_width(), f.map_height());
  cairo_stroke(cr);
  cairo_set_font_size(cr, 12);
  cairo_move_to(cr, f.x(lo.x()) + f.map_width() / 2 - 16, f.y(lo.y()) + 38);
  cairo_show_text(cr, "x [m]");
  cairo_save(cr);
  cairo_move_to(cr, 18, f.y(lo.y()) - f.map_height() / 2 + 16);
  cairo_rotate(cr, -M_PI / 2);
  cairo_show_text(cr, "y [m]");
  cairo_restore(cr);
}

void draw_objects(cairo_t* cr, const Frame& f, const Scenario& s, bool circles) {
  if (circles) {
    const double dashes[] = {5.0, 3.0};
    for (const Circle& c : s.circles) {
      cairo_new_sub_path(cr);
      cairo_arc(cr, f.x(c.center.x()), f.y(c.center.y()), f.len(c.radius), 0, 2 * M_PI);
      set(cr, kCircle, 0.12);
      cairo_fill_preserve(cr);
      set(cr, kCircle);
      cairo_set_line_width(cr, 1.2);
      cairo_set_dash(cr, dashes, 2, 0);
      cairo_stroke(cr);
      cairo_set_dash(cr, nullptr, 0, 0);
    }
  }
  set(cr, kObject);
  for (const ObjectSpec& o : s.objects) {
    const double side = std::max(4.0, f.len(o.size));
    cairo_rectangle(cr, f.x(o.position.x()) - side / 2, f.y(o.position.y()) - side / 2, side, side);
  }
  cairo_fill(cr);
}

// A robot's footprint with a heading tick; filled for goals.
void draw_robot(cairo_t* cr, const Frame& f, const Pose2& p, double radius, const Rgb& c,
                bool goal) {
  const double x = f.x(p.x), y = f.y(p.y), r = f.len(radius);
  cairo_new_sub_path(cr);
  cairo_arc(cr, x, y, r, 0, 2 * M_PI);
  set(cr, c, goal ? 0.25 : 0.0);
  cairo_fill_preserve(cr);
  set(cr, c);
  cairo_set_line_width(cr, 1.5);
  cairo_stroke(cr);
  cairo_move_to(cr, x, y);
  cairo_line_to(cr, x + r * std::cos(p.phi), y - r * std::sin(p.phi));
  cairo_stroke(cr);
}

// Objects that check 6 (gathering) says are never under the net: a red ring around each.
void draw_missed_objects(cairo_t* cr, const Frame& f, const Scenario& s, const Plan& plan) {
  set(cr, kBad);
  cairo_set_line_width(cr, 2.0);
  for (const Violation& v : plan.violations) {
    if (v.check != FeasibilityCheck::kGathering || v.index < 0 ||
        static_cast<std::size_t>(v.index) >= s.objects.size()) {
      continue;
    }
    const Vec2& c = s.objects[static_cast<std::size_t>(v.index)].position;
    cairo_new_sub_path(cr);
    cairo_arc(cr, f.x(c.x()), f.y(c.y()), 8, 0, 2 * M_PI);
  }
  cairo_stroke(cr);
}

void draw_plan(cairo_t* cr, const Frame& f, const Plan& plan, int every) {
  const std::size_t n = std::min(plan.left.size(), plan.right.size());
  set(cr, kChord, 0.8);
  cairo_set_line_width(cr, 1.0);
  for (std::size_t i = 0; i < n; ++i) {
    if (i % static_cast<std::size_t>(every) != 0 && i + 1 != n) continue;
    cairo_move_to(cr, f.x(plan.left[i].x), f.y(plan.left[i].y));
    cairo_line_to(cr, f.x(plan.right[i].x), f.y(plan.right[i].y));
  }
  cairo_stroke(cr);
  for (const auto& [traj, colour] :
       {std::pair{&plan.left, kLeft}, std::pair{&plan.right, kRight}}) {
    if (traj->empty()) continue;
    set(cr, colour);
    cairo_set_line_width(cr, 2.0);
    cairo_move_to(cr, f.x(traj->front().x), f.y(traj->front().y));
    for (const auto& p : *traj) cairo_line_to(cr, f.x(p.x), f.y(p.y));
    cairo_stroke(cr);
  }
  // Checks of the pair (separation at point i, enclosure at step i): that chord in red.
  set(cr, kBad);
  cairo_set_line_width(cr, 1.5);
  for (const Violation& v : plan.violations) {
    const bool of_the_pair =
        v.check == FeasibilityCheck::kSeparation || v.check == FeasibilityCheck::kEnclosure;
    if (v.robot || !of_the_pair || v.index < 0) continue;
    const auto i = static_cast<std::size_t>(v.index);
    if (i >= n) continue;
    cairo_move_to(cr, f.x(plan.left[i].x), f.y(plan.left[i].y));
    cairo_line_to(cr, f.x(plan.right[i].x), f.y(plan.right[i].y));
  }
  cairo_stroke(cr);
  // Where a check fails at a point of one robot, a small cross.
  set(cr, kInk);
  cairo_set_line_width(cr, 1.2);
  for (const Violation& v : plan.violations) {
    if (!v.robot || v.index < 0) continue;
    const Trajectory& t = *v.robot == "left" ? plan.left : plan.right;
    if (static_cast<std::size_t>(v.index) >= t.size()) continue;
    const double x = f.x(t[v.index].x), y = f.y(t[v.index].y);
    cairo_move_to(cr, x - 4, y - 4);
    cairo_line_to(cr, x + 4, y + 4);
    cairo_move_to(cr, x - 4, y + 4);
    cairo_line_to(cr, x + 4, y - 4);
  }
  cairo_stroke(cr);
}

void draw_net_shapes(cairo_t* cr, const Frame& f, const std::vector<std::vector<Vec2>>& nets) {
  set(cr, kNet, 0.85);
  cairo_set_line_width(cr, 1.6);
  for (const auto& net : nets) {
    if (net.size() < 2) continue;
    cairo_move_to(cr, f.x(net.front().x()), f.y(net.front().y()));
    for (const Vec2& p : net) cairo_line_to(cr, f.x(p.x()), f.y(p.y()));
  }
  cairo_stroke(cr);
}

void draw_overlays(cairo_t* cr, const Frame& f, const std::vector<PathOverlay>& overlays) {
  cairo_set_line_width(cr, 1.2);
  for (const PathOverlay& o : overlays) {
    set(cr, {o.colour.r, o.colour.g, o.colour.b}, 0.7);
    for (const auto& path : o.paths) {
      if (path.size() < 2) continue;
      cairo_move_to(cr, f.x(path.front().x()), f.y(path.front().y()));
      for (const Vec2& p : path) cairo_line_to(cr, f.x(p.x()), f.y(p.y()));
    }
    cairo_stroke(cr);
  }
}

// Each ribbon as one filled polygon: out along one side of the path, back along the other,
// offset along the normal of the path's direction at each point (central differences).
void draw_bands(cairo_t* cr, const Frame& f, const std::vector<PathBand>& bands) {
  for (const PathBand& b : bands) {
    const std::size_t n = b.centre.size();
    if (n < 2) continue;
    std::vector<Vec2> normal(n);
    for (std::size_t i = 0; i < n; ++i) {
      const Vec2 d = b.centre[std::min(i + 1, n - 1)] - b.centre[i == 0 ? 0 : i - 1];
      normal[i] = d.norm() > 1e-12 ? Vec2(Vec2(-d.y(), d.x()) / d.norm()) : Vec2(Vec2::Zero());
    }
    set(cr, {b.colour.r, b.colour.g, b.colour.b}, 0.35);
    for (std::size_t i = 0; i < n; ++i) {
      const Vec2 p = b.centre[i] + b.half_width[i] * normal[i];
      if (i == 0)
        cairo_move_to(cr, f.x(p.x()), f.y(p.y()));
      else
        cairo_line_to(cr, f.x(p.x()), f.y(p.y()));
    }
    for (std::size_t i = n; i-- > 0;) {
      const Vec2 p = b.centre[i] - b.half_width[i] * normal[i];
      cairo_line_to(cr, f.x(p.x()), f.y(p.y()));
    }
    cairo_close_path(cr);
    cairo_fill(cr);
  }
}

enum class Swatch { kBox, kSquare, kDashedCircle, kLine, kThinLine, kRing, kDisc, kCross };

void draw_legend(cairo_t* cr, double x0, double y0, bool with_plan, const char* net_label,
                 const std::vector<PathOverlay>& overlays, const std::vector<PathBand>& bands) {
  struct Entry {
    Swatch swatch;
    Rgb colour;
    const char* label;
  };
  std::vector<Entry> entries = {{Swatch::kBox, kObstacle, "obstacle / outside"},
                                {Swatch::kSquare, kObject, "object"},
                                {Swatch::kDashedCircle, kCircle, "object circle (+ margin)"},
                                {Swatch::kRing, kInk, "start (robot footprint)"},
                                {Swatch::kDisc, kInk, "goal"}};
  if (with_plan) {
    entries.push_back({Swatch::kLine, kLeft, "left robot"});
    entries.push_back({Swatch::kLine, kRight, "right robot"});
    entries.push_back({Swatch::kThinLine, kChord, "net chord"});
    entries.push_back({Swatch::kCross, kInk, "failed check (robot)"});
    entries.push_back({Swatch::kLine, kBad, "failed check (chord)"});
  }
  if (net_label != nullptr) entries.push_back({Swatch::kLine, kNet, net_label});
  for (const PathOverlay& o : overlays) {
    entries.push_back({Swatch::kLine, {o.colour.r, o.colour.g, o.colour.b}, o.label.c_str()});
  }
  for (const PathBand& b : bands) {
    if (!b.label.empty())
      entries.push_back({Swatch::kBox, {b.colour.r, b.colour.g, b.colour.b}, b.label.c_str()});
  }
  const double row = 20, w = kLegendWidth - 24;
  set(cr, {1, 1, 1});
  cairo_rectangle(cr, x0, y0, w, row * entries.size() + 10);
  cairo_fill_preserve(cr);
  set(cr, kInk);
  cairo_set_line_width(cr, 0.8);
  cairo_stroke(cr);
  cairo_set_font_size(cr, 11);
  for (std::size_t k = 0; k < entries.size(); ++k) {
    const Entry& e = entries[k];
    const double cx = x0 + 18, cy = y0 + 15 + row * k;
    set(cr, e.colour);
    cairo_set_line_width(cr, 1.5);
    switch (e.swatch) {
      case Swatch::kBox:
        cairo_rectangle(cr, cx - 8, cy - 6, 16, 12);
        cairo_fill(cr);
        break;
      case Swatch::kSquare:
        cairo_rectangle(cr, cx - 3, cy - 3, 6, 6);
        cairo_fill(cr);
        break;
      case Swatch::kDashedCircle: {
        const double dashes[] = {3.0, 2.0};
        cairo_set_dash(cr, dashes, 2, 0);
        cairo_new_sub_path(cr);
        cairo_arc(cr, cx, cy, 7, 0, 2 * M_PI);
        cairo_stroke(cr);
        cairo_set_dash(cr, nullptr, 0, 0);
        break;
      }
      case Swatch::kLine:
      case Swatch::kThinLine:
        cairo_set_line_width(cr, e.swatch == Swatch::kLine ? 2.0 : 1.0);
        cairo_move_to(cr, cx - 10, cy);
        cairo_line_to(cr, cx + 10, cy);
        cairo_stroke(cr);
        break;
      case Swatch::kRing:
      case Swatch::kDisc:
        cairo_new_sub_path(cr);
        cairo_arc(cr, cx, cy, 6, 0, 2 * M_PI);
        if (e.swatch == Swatch::kDisc) {
          set(cr, e.colour, 0.25);
          cairo_fill_preserve(cr);
          set(cr, e.colour);
        }
        cairo_stroke(cr);
        break;
      case Swatch::kCross:
        cairo_move_to(cr, cx - 4, cy - 4);
        cairo_line_to(cr, cx + 4, cy + 4);
        cairo_move_to(cr, cx - 4, cy + 4);
        cairo_line_to(cr, cx + 4, cy - 4);
        cairo_stroke(cr);
        break;
    }
    set(cr, kInk);
    cairo_move_to(cr, x0 + 36, cy + 4);
    cairo_show_text(cr, e.label);
  }
}

std::string default_title(const Scenario& s, const Plan* plan) {
  if (plan == nullptr) return s.name;
  std::string t = s.name + " - " + to_string(plan->status) + ", net " + fmt(plan->net_length, 2) +
                  " m, N = " + std::to_string(plan->left.size());
  if (!plan->violations.empty())
    t += ", " + std::to_string(plan->violations.size()) + " violations";
  return t;
}

void draw(cairo_t* cr, const Frame& f, const Scenario& s, const Plan* plan, const PlotOptions& o,
          double width) {
  set(cr, {1, 1, 1});
  cairo_paint(cr);
  cairo_select_font_face(cr, "sans-serif", CAIRO_FONT_SLANT_NORMAL, CAIRO_FONT_WEIGHT_NORMAL);
  draw_free_space(cr, f);
  draw_axes(cr, f);  // the grid lines go under the obstacles
  draw_obstacles(cr, f, s.grid);
  draw_objects(cr, f, s, o.show_circles);
  if (o.show_robots) {
    draw_robot(cr, f, s.start_left, s.robot_radius, kLeft, false);
    draw_robot(cr, f, s.start_right, s.robot_radius, kRight, false);
    draw_robot(cr, f, s.goal_left, s.robot_radius, kLeft, true);
    draw_robot(cr, f, s.goal_right, s.robot_radius, kRight, true);
  }
  if (plan != nullptr) {
    draw_plan(cr, f, *plan, o.chord_every);
    draw_missed_objects(cr, f, s, *plan);
  }
  draw_net_shapes(cr, f, o.net_shapes);
  draw_bands(cr, f, o.bands);
  draw_overlays(cr, f, o.overlays);
  draw_legend(cr, width - kLegendWidth + 12, kMarginTop, plan != nullptr,
              o.net_shapes.empty() ? nullptr : o.net_shapes_label.c_str(), o.overlays, o.bands);
  set(cr, kInk);
  cairo_set_font_size(cr, 14);
  cairo_move_to(cr, kMarginLeft, 22);
  const std::string title = o.title.empty() ? default_title(s, plan) : o.title;
  cairo_show_text(cr, title.c_str());
}

}  // namespace

void PlotOptions::validate() const {
  if (chord_every < 1)
    throw PlotError("chord_every must be at least 1, got " + std::to_string(chord_every));
  if (!(pixels_per_metre > 0) || !std::isfinite(pixels_per_metre) || pixels_per_metre > 2000) {
    throw PlotError("pixels_per_metre must be in (0, 2000], got " + fmt(pixels_per_metre, 3));
  }
  for (const auto& net : net_shapes) {
    for (const Vec2& p : net) {
      if (!p.allFinite()) throw PlotError("a net shape has a point that is not finite");
    }
  }
  for (const PathOverlay& o : overlays) {
    for (const auto& path : o.paths) {
      for (const Vec2& p : path) {
        if (!p.allFinite())
          throw PlotError("overlay '" + o.label + "' has a point that is not finite");
      }
    }
  }
  for (const PathBand& b : bands) {
    if (b.centre.size() != b.half_width.size()) {
      throw PlotError("band '" + b.label + "': " + std::to_string(b.centre.size()) +
                      " points but " + std::to_string(b.half_width.size()) + " widths");
    }
    for (std::size_t i = 0; i < b.centre.size(); ++i) {
      if (!b.centre[i].allFinite() || !std::isfinite(b.half_width[i]) || b.half_width[i] < 0)
        throw PlotError("band '" + b.label + "': point " + std::to_string(i) +
                        " is not finite or its width is negative");
    }
  }
  if (title.size() > kMaxTitle) {
    throw PlotError("the title must be at most " + std::to_string(kMaxTitle) + " bytes, got " +
                    std::to_string(title.size()));
  }
}

void plot_plan(const Scenario& scenario, const Plan* plan, const std::filesystem::path& out,
               const PlotOptions& options) {
  options.validate();
  if (scenario.grid.width() <= 0) throw PlotError("the scenario has no map");
  const Vec2 size = scenario.grid.size_m();
  const double ppm =
      std::min(options.pixels_per_metre, kMaxSidePixels / std::max(size.x(), size.y()));
  const Frame frame(scenario.grid, ppm);
  const double width = std::ceil(kMarginLeft + frame.map_width() + 16 + kLegendWidth);
  const double height =
      std::ceil(std::max(kMarginTop + frame.map_height() + kMarginBottom, kMarginTop + 300.0));

  internal::draw_to_file(out, width, height,
                         [&](cairo_t* cr) { draw(cr, frame, scenario, plan, options, width); });
}

}  // namespace duo::core
