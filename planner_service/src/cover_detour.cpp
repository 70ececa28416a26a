#include "duo/planner/cover_detour.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <queue>
#include <stdexcept>
#include <string>

namespace duo::planner {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

// The map's cells where a robot may be: clear of obstacles and outside every circle.
class FreeCells {
 public:
  FreeCells(const core::DistanceField& field, const std::vector<core::Circle>& circles,
            double clearance)
      : field_(field), circles_(circles), clearance_(clearance), grid_(field.grid()) {
    free_.assign(static_cast<std::size_t>(grid_.width() * grid_.height()), 0);
    for (int iy = 0; iy < grid_.height(); ++iy) {
      for (int ix = 0; ix < grid_.width(); ++ix)
        free_[index(ix, iy)] = point_free(grid_.cell_center(ix, iy));
    }
  }

  bool point_free(const core::Vec2& p) const {
    if (field_.distance(p) < clearance_) return false;
    for (const core::Circle& c : circles_) {
      if ((p - c.center).norm() < c.radius) return false;
    }
    return true;
  }
  bool segment_free(const core::Vec2& a, const core::Vec2& b) const {
    const int n = std::max(1, static_cast<int>(std::ceil((b - a).norm() / 0.01)));
    for (int k = 0; k <= n; ++k) {
      if (!point_free(a + (b - a) * (static_cast<double>(k) / n))) return false;
    }
    return true;
  }

  // Grid distances from `source` to every cell (8-connected, free cells only).
  std::vector<double> distances_from(const core::Vec2& source) const {
    std::vector<double> d(free_.size(), kInf);
    const int s = nearest_free(source);
    if (s < 0) return d;
    using Item = std::pair<double, int>;
    std::priority_queue<Item, std::vector<Item>, std::greater<>> open;
    d[static_cast<std::size_t>(s)] = 0.0;
    open.push({0.0, s});
    const double res = grid_.resolution();
    while (!open.empty()) {
      const auto [dist, cell] = open.top();
      open.pop();
      if (dist > d[static_cast<std::size_t>(cell)]) continue;
      const int cx = cell % grid_.width(), cy = cell / grid_.width();
      for (int dy = -1; dy <= 1; ++dy) {
        for (int dx = -1; dx <= 1; ++dx) {
          if (dx == 0 && dy == 0) continue;
          const int nx = cx + dx, ny = cy + dy;
          if (!grid_.in_bounds(nx, ny) || !free_[index(nx, ny)]) continue;
          if (dx != 0 && dy != 0 && (!free_[index(cx + dx, cy)] || !free_[index(cx, cy + dy)]))
            continue;
          const double nd = dist + res * (dx != 0 && dy != 0 ? std::numbers::sqrt2 : 1.0);
          if (nd < d[index(nx, ny)]) {
            d[index(nx, ny)] = nd;
            open.push({nd, static_cast<int>(index(nx, ny))});
          }
        }
      }
    }
    return d;
  }

  double distance_at(const std::vector<double>& d, const core::Vec2& p) const {
    const int c = nearest_free(p);
    return c < 0 ? kInf
                 : d[static_cast<std::size_t>(c)] +
                       (p - grid_.cell_center(c % grid_.width(), c / grid_.width())).norm();
  }

  // The way from `from` down the distances to their source, shortened by line of sight.
  std::vector<core::Vec2> path_to_source(const std::vector<double>& d, const core::Vec2& from,
                                         const core::Vec2& source) const {
    std::vector<core::Vec2> cells{from};
    int c = nearest_free(from);
    while (c >= 0 && d[static_cast<std::size_t>(c)] > 0) {
      const int cx = c % grid_.width(), cy = c / grid_.width();
      int best = -1;
      double bd = d[static_cast<std::size_t>(c)];
      for (int dy = -1; dy <= 1; ++dy) {
        for (int dx = -1; dx <= 1; ++dx) {
          const int nx = cx + dx, ny = cy + dy;
          if (!grid_.in_bounds(nx, ny)) continue;
          if (d[index(nx, ny)] < bd) bd = d[index(nx, ny)], best = static_cast<int>(index(nx, ny));
        }
      }
      if (best < 0) break;
      c = best;
      cells.push_back(grid_.cell_center(c % grid_.width(), c / grid_.width()));
    }
    cells.push_back(source);
    // Line-of-sight shortening: from each kept point, jump to the farthest visible one.
    std::vector<core::Vec2> out{cells.front()};
    std::size_t i = 0;
    while (i + 1 < cells.size()) {
      std::size_t j = cells.size() - 1;
      while (j > i + 1 && !segment_free(cells[i], cells[j])) --j;
      out.push_back(cells[j]);
      i = j;
    }
    return out;
  }

 private:
  std::size_t index(int ix, int iy) const {
    return static_cast<std::size_t>(iy) * grid_.width() + ix;
  }
  int nearest_free(const core::Vec2& p) const {
    const Eigen::Vector2i c = grid_.cell_of(p);
    int best = -1;
    double bd = kInf;
    for (int r = 0; r <= 3 && best < 0; ++r) {
      for (int dy = -r; dy <= r; ++dy) {
        for (int dx = -r; dx <= r; ++dx) {
          const int nx = c.x() + dx, ny = c.y() + dy;
          if (!grid_.in_bounds(nx, ny) || !free_[index(nx, ny)]) continue;
          const double dd = (grid_.cell_center(nx, ny) - p).norm();
          if (dd < bd) bd = dd, best = static_cast<int>(index(nx, ny));
        }
      }
    }
    return best;
  }

  const core::DistanceField& field_;
  const std::vector<core::Circle>& circles_;
  double clearance_;
  const core::OccupancyGrid& grid_;
  std::vector<char> free_;
};

// A polyline resampled every `spacing` metres, ends included.
std::vector<core::Vec2> densify(const std::vector<core::Vec2>& poly, double spacing) {
  std::vector<core::Vec2> out{poly.front()};
  for (std::size_t i = 1; i < poly.size(); ++i) {
    const core::Vec2 a = poly[i - 1], b = poly[i];
    const int n = std::max(1, static_cast<int>(std::ceil((b - a).norm() / spacing)));
    for (int k = 1; k <= n; ++k) out.push_back(a + (b - a) * (static_cast<double>(k) / n));
  }
  return out;
}

// A detour: where it leaves the path, which robot covers, and the two robots' targets.
struct Candidate {
  double cost{kInf};
  std::size_t at{0};
  bool left_covers{true};
  core::Vec2 cover, partner;
};

// The search for one circle's detour, over cover points round it, partner points along the
// line through its centre and the place and roles along the path.
struct DetourSearch {
  const DuoPath& fine;
  const FreeCells& cells;
  const core::DistanceField& field;
  const CoverDetourOptions& o;

  // The detour whose longer drive is shortest; cost kInf when none is possible.
  Candidate best_for(const core::Circle& circle) const {
    const double rp = circle.radius + o.circle_pad;
    Candidate best;
    for (int k = 0; k < o.directions; ++k) {
      const double a = 2.0 * std::numbers::pi * k / o.directions;
      const core::Vec2 u(std::cos(a), std::sin(a));
      const core::Vec2 cover = circle.center + rp * u;
      if (!cells.point_free(cover)) continue;
      const std::vector<double> to_cover = cells.distances_from(cover);
      for (int s = 0; s < o.partner_steps; ++s) {
        // Partner points beyond the circle on the other side, within the net.
        const double t_lo = std::max(rp, o.separation_min - rp), t_hi = o.separation_max - rp;
        if (t_hi < t_lo) break;
        const double frac =
            o.partner_steps == 1 ? 0.0 : static_cast<double>(s) / (o.partner_steps - 1);
        const double t = t_lo + (t_hi - t_lo) * frac;
        const core::Vec2 partner = circle.center - t * u;
        if (!cells.point_free(partner) || !chord_clear(cover, partner)) continue;
        const std::vector<double> to_partner = cells.distances_from(partner);
        best_leave(cover, partner, to_cover, to_partner, &best);
      }
    }
    return best;
  }

  // The net's chord between the two targets keeps the clearance from obstacles.
  bool chord_clear(const core::Vec2& cover, const core::Vec2& partner) const {
    bool clear = true;
    for (double f = 0; f <= 1.0 && clear; f += 0.02) {
      clear = field.distance(cover + f * (partner - cover)) >= o.chord_clearance;
    }
    return clear;
  }

  // Leave the path where the two drives together are shortest (every 5th point), with
  // either robot as the coverer; improves `best`.
  void best_leave(const core::Vec2& cover, const core::Vec2& partner,
                  const std::vector<double>& to_cover, const std::vector<double>& to_partner,
                  Candidate* best) const {
    for (std::size_t i = 1; i + 1 < fine.left.size(); i += 5) {
      for (const bool left_covers : {true, false}) {
        const State& c_robot = left_covers ? fine.left[i] : fine.right[i];
        const State& p_robot = left_covers ? fine.right[i] : fine.left[i];
        // The coverer stays on its side of the chord's line: left is +90 degrees from
        // the direction right -> left, so the chord keeps its orientation.
        const core::Vec2 leftp = left_covers ? cover : partner,
                         rightp = left_covers ? partner : cover;
        const core::Vec2 before = fine.left[i].head<2>() - fine.right[i].head<2>();
        if (before.dot(leftp - rightp) < 0) continue;
        // The robots drive at once: the longer drive is the time the detour takes.
        const double dc = cells.distance_at(to_cover, c_robot.head<2>());
        const double dp = cells.distance_at(to_partner, p_robot.head<2>());
        const double cost = std::max(dc, dp) + 0.1 * std::min(dc, dp);
        if (cost < best->cost) *best = {cost, i, left_covers, cover, partner};
      }
    }
  }
};

// A robot's drive from `from` to `target` and back, 1 cm apart.
std::vector<core::Vec2> round_trip(const FreeCells& cells, const State& from,
                                   const core::Vec2& target) {
  const std::vector<double> d = cells.distances_from(target);
  std::vector<core::Vec2> way = densify(cells.path_to_source(d, from.head<2>(), target), 0.01);
  std::vector<core::Vec2> back(way.rbegin() + 1, way.rend());
  way.insert(way.end(), back.begin(), back.end());
  return way;
}

// The interior points of a drive stretched to n points (ends excluded): the shorter drive
// gets the longer one's number of points (it drives slower; the retiming gives both their
// time).
RobotPath stretched(const std::vector<core::Vec2>& w, std::size_t n) {
  RobotPath out;
  for (std::size_t q = 1; q + 1 < n; ++q) {
    const double f =
        static_cast<double>(q) * static_cast<double>(w.size() - 1) / static_cast<double>(n - 1);
    const std::size_t lo = std::min(static_cast<std::size_t>(f), w.size() - 2);
    const core::Vec2 p = w[lo] + (f - static_cast<double>(lo)) * (w[lo + 1] - w[lo]);
    out.emplace_back(p.x(), p.y(), 0.0);
  }
  return out;
}

// Inserts the detour `best` into both robots' paths after point best.at; moves the tips
// found so far that lie behind it and adds this detour's.
void splice_detour(DuoPath& fine, const Candidate& best, const FreeCells& cells,
                   CoverDetours* result) {
  RobotPath& coverer = best.left_covers ? fine.left : fine.right;
  RobotPath& partner = best.left_covers ? fine.right : fine.left;
  const std::vector<core::Vec2> a = round_trip(cells, coverer[best.at], best.cover);
  const std::vector<core::Vec2> b = round_trip(cells, partner[best.at], best.partner);
  const std::size_t n = std::max(a.size(), b.size());
  const RobotPath da = stretched(a, n), db = stretched(b, n);
  const auto at = static_cast<std::ptrdiff_t>(best.at) + 1;
  // Both robots return to point `at`, so it appears again after the detour.
  RobotPath ca = da, cb = db;
  ca.push_back(coverer[best.at]);
  cb.push_back(partner[best.at]);
  coverer.insert(coverer.begin() + at, ca.begin(), ca.end());
  partner.insert(partner.begin() + at, cb.begin(), cb.end());
  for (std::size_t& tip : result->tips) {
    if (tip >= static_cast<std::size_t>(at)) tip += ca.size();
  }
  // Both drives reach their targets half-way through (a round trip each).
  result->tips.push_back(static_cast<std::size_t>(at) + (n - 1) / 2 - 1);
}

}  // namespace

void CoverDetourOptions::validate() const {
  if (!(robot_clearance > 0) || !(separation_min > 0) || !(separation_max > separation_min) ||
      !(circle_pad >= 0) || !(chord_clearance >= 0) || directions < 4 || partner_steps < 1) {
    throw std::invalid_argument(
        "cover detour: clearances and the separation band must be positive and ordered, "
        "directions >= 4, partner_steps >= 1");
  }
}

CoverDetours insert_cover_detours(DuoPath& fine, const std::vector<int>& circles_to_cover,
                                  const std::vector<core::Circle>& circles,
                                  const core::DistanceField& field, const CoverDetourOptions& o) {
  o.validate();
  if (fine.left.size() != fine.right.size() || fine.left.size() < 2) {
    throw std::invalid_argument(
        "cover detour: both robots need the same number of points, at least 2");
  }
  const FreeCells cells(field, circles, o.robot_clearance);
  CoverDetours result;
  // One circle at a time: each detour is searched on the path with the earlier ones in it.
  for (int j : circles_to_cover) {
    const Candidate best =
        DetourSearch{fine, cells, field, o}.best_for(circles.at(static_cast<std::size_t>(j)));
    if (!std::isfinite(best.cost)) {
      result.missed.push_back(j);
      continue;
    }
    splice_detour(fine, best, cells, &result);
  }
  return result;
}

}  // namespace duo::planner
