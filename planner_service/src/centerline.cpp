#include "duo/planner/centerline.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <queue>
#include <sstream>
#include <stdexcept>
#include <string>

#include "require.hpp"

namespace duo::planner {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

// Clearance of every cell centre, and which cells may be entered.
struct SearchGrid {
  const core::OccupancyGrid* grid{nullptr};
  std::vector<double> clearance;
  std::vector<std::uint8_t> allowed;  // clearance >= minimum, or a waypoint's own cell
  int width{0}, height{0};

  int id(int ix, int iy) const { return iy * width + ix; }
  bool inside(int ix, int iy) const { return ix >= 0 && iy >= 0 && ix < width && iy < height; }
};

struct Dijkstra {
  std::vector<double> dist;
  std::vector<int> parent;
};

// Step multiplier from the clearance at both ends: 1 with room for the duo, more when tight.
double penalty(const SearchGrid& g, int cell, const CenterlineOptions& o) {
  const double missing = std::max(0.0, o.clearance_preferred - g.clearance[cell]);
  return 1.0 + o.clearance_penalty * missing / o.clearance_preferred;
}

Dijkstra run_dijkstra(const SearchGrid& g, int source, const CenterlineOptions& o) {
  Dijkstra d;
  d.dist.assign(g.clearance.size(), kInf);
  d.parent.assign(g.clearance.size(), -1);
  using Item = std::pair<double, int>;  // ties broken by cell id: deterministic
  std::priority_queue<Item, std::vector<Item>, std::greater<>> open;
  d.dist[source] = 0.0;
  open.emplace(0.0, source);
  const double res = g.grid->resolution();
  while (!open.empty()) {
    const auto [cost, cell] = open.top();
    open.pop();
    if (cost > d.dist[cell]) continue;
    const int cx = cell % g.width, cy = cell / g.width;
    for (int dy = -1; dy <= 1; ++dy) {
      for (int dx = -1; dx <= 1; ++dx) {
        if (dx == 0 && dy == 0) continue;
        const int nx = cx + dx, ny = cy + dy;
        if (!g.inside(nx, ny)) continue;
        const int next = g.id(nx, ny);
        if (!g.allowed[next]) continue;
        // No corner cutting past a blocked cell.
        if (dx != 0 && dy != 0 && (!g.allowed[g.id(cx + dx, cy)] || !g.allowed[g.id(cx, cy + dy)]))
          continue;
        const double step = res * ((dx != 0 && dy != 0) ? std::sqrt(2.0) : 1.0);
        const double c = cost + step * 0.5 * (penalty(g, cell, o) + penalty(g, next, o));
        if (c < d.dist[next]) {
          d.dist[next] = c;
          d.parent[next] = cell;
          open.emplace(c, next);
        }
      }
    }
  }
  return d;
}

// Minimum clearance along the straight segment a-b, sampled at a quarter cell.
double segment_clearance(const core::DistanceField& field, const core::Vec2& a, const core::Vec2& b,
                         double res) {
  const int n = std::max(1, static_cast<int>(std::ceil((b - a).norm() / (0.25 * res))));
  double m = kInf;
  for (int k = 0; k <= n; ++k) m = std::min(m, field.distance(a + (b - a) * (double(k) / n)));
  return m;
}

// Line-of-sight shortcuts that never pass closer to an obstacle than the path they replace
// (or than the preferred clearance, whichever is less).
std::vector<core::Vec2> shortcut(const std::vector<core::Vec2>& path,
                                 const core::DistanceField& field, double preferred, double res) {
  if (path.size() <= 2) return path;
  std::vector<core::Vec2> out = {path.front()};
  std::size_t i = 0;
  while (i + 1 < path.size()) {
    std::size_t best = i + 1;
    double replaced_min = field.distance(path[i]);
    for (std::size_t j = i + 1; j < path.size(); ++j) {
      replaced_min = std::min(replaced_min, field.distance(path[j]));
      const double need = std::min(preferred, replaced_min) - 1e-6;
      if (segment_clearance(field, path[i], path[j], res) >= need) {
        best = j;
      } else if (j > best + 8) {
        break;  // far past the last visible point: stop looking
      }
    }
    out.push_back(path[best]);
    i = best;
  }
  return out;
}

// Bounded Chaikin corner cutting: each interior corner is replaced by two points at most
// `cut_max` from it along its two segments, when the new segment keeps the clearance.
std::vector<core::Vec2> round_corners(const std::vector<core::Vec2>& path,
                                      const core::DistanceField& field, const CenterlineOptions& o,
                                      double res) {
  std::vector<core::Vec2> cur = path;
  for (int round = 0; round < o.corner_rounds; ++round) {
    if (cur.size() < 3) break;
    std::vector<core::Vec2> next = {cur.front()};
    for (std::size_t k = 1; k + 1 < cur.size(); ++k) {
      const core::Vec2 a = cur[k - 1], v = cur[k], b = cur[k + 1];
      const core::Vec2 ua = a - v, ub = b - v;
      const double la = ua.norm(), lb = ub.norm();
      if (la < 1e-9 || lb < 1e-9) continue;  // duplicate point: drop it
      const double turn = std::acos(std::clamp(-ua.dot(ub) / (la * lb), -1.0, 1.0));
      if (turn < 0.02) {
        next.push_back(v);
        continue;
      }
      const core::Vec2 pa = v + ua * (std::min(o.corner_cut_max, 0.25 * la) / la);
      const core::Vec2 pb = v + ub * (std::min(o.corner_cut_max, 0.25 * lb) / lb);
      const double need = std::min(o.clearance_preferred, field.distance(v)) - 1e-6;
      if (segment_clearance(field, pa, pb, res) >= std::min(need, o.clearance_min)) {
        next.push_back(pa);
        next.push_back(pb);
      } else {
        next.push_back(v);
      }
    }
    next.push_back(cur.back());
    cur = std::move(next);
  }
  return cur;
}

std::string describe_waypoint(int k, int m) {
  if (k == 0) return "the start midpoint";
  if (k == m + 1) return "the goal midpoint";
  return "circle " + std::to_string(k - 1);
}

// Every cell's clearance, and the cells a leg may enter: those with the minimum clearance.
SearchGrid make_search_grid(const core::OccupancyGrid& grid, const core::DistanceField& field,
                            const CenterlineOptions& options) {
  SearchGrid g;
  g.grid = &grid;
  g.width = grid.width();
  g.height = grid.height();
  g.clearance.resize(static_cast<std::size_t>(g.width) * g.height);
  g.allowed.resize(g.clearance.size());
  for (int iy = 0; iy < g.height; ++iy) {
    for (int ix = 0; ix < g.width; ++ix) {
      const double c = field.distance(grid.cell_center(ix, iy));
      g.clearance[g.id(ix, iy)] = c;
      g.allowed[g.id(ix, iy)] = c >= options.clearance_min ? 1 : 0;
    }
  }
  return g;
}

// The waypoints: start midpoint, circle centres, goal midpoint (numbered 0..M+1), and their
// cells.
struct Waypoints {
  std::vector<core::Vec2> points;
  std::vector<int> cells;
  int m{0};  // circles
};

// Each waypoint's cell is opened in `g`: a waypoint's own cell may always be entered and
// left, even where it lacks the clearance, so that every waypoint can end a leg.
Waypoints locate_waypoints(const core::Scenario& scenario, SearchGrid& g) {
  Waypoints w;
  w.m = static_cast<int>(scenario.circles.size());
  w.points.push_back(0.5 * (scenario.start_left.position() + scenario.start_right.position()));
  for (const core::Circle& c : scenario.circles) w.points.push_back(c.center);
  w.points.push_back(0.5 * (scenario.goal_left.position() + scenario.goal_right.position()));
  for (std::size_t k = 0; k < w.points.size(); ++k) {
    const Eigen::Vector2i c = g.grid->cell_of(w.points[k]);
    if (!g.inside(c.x(), c.y())) {
      throw NoPathError("centerline: " + describe_waypoint(static_cast<int>(k), w.m) +
                        " lies outside the map");
    }
    w.cells.push_back(g.id(c.x(), c.y()));
    g.allowed[w.cells.back()] = 1;
  }
  return w;
}

// One search from every waypoint but the goal, and the leg costs they give.
struct LegSearches {
  std::vector<Dijkstra> from;             // from waypoint a, for every a but the goal
  std::vector<std::vector<double>> cost;  // (M+2)x(M+2), for order_visits
};

// One search from every waypoint but the goal gives all leg costs (symmetric: the goal's row
// is filled from the others' searches). Throws NoPathError for a waypoint the start cannot
// reach, before the visit order is searched on infinite costs.
LegSearches search_legs(const SearchGrid& g, const Waypoints& w, const CenterlineOptions& options) {
  LegSearches legs;
  const std::vector<int>& cells = w.cells;
  const std::size_t count = cells.size();
  legs.cost.assign(count, std::vector<double>(count, 0.0));
  for (std::size_t a = 0; a + 1 < count; ++a) {
    legs.from.push_back(run_dijkstra(g, cells[a], options));
    for (std::size_t b = 0; b < count; ++b) {
      if (b == a) continue;
      const double d = legs.from[a].dist[cells[b]];
      legs.cost[a][b] = d;
      if (b == count - 1) legs.cost[b][a] = d;
    }
  }
  for (std::size_t k = 1; k < count; ++k) {
    if (legs.cost[0][k] == kInf) {
      std::ostringstream msg;
      msg << "centerline: no path from the start midpoint to "
          << describe_waypoint(static_cast<int>(k), w.m) << " with clearance "
          << options.clearance_min << " m";
      throw NoPathError(msg.str());
    }
  }
  return legs;
}

// The waypoints in visit order, each circle's pulled toward the line through its neighbours
// by at most waypoint_slack from the centre: the net spans the centre from there (the
// baseline widens to cover the whole circle), and the path loses the zigzag a wide net does
// not need. A pull that would leave the minimum clearance is halved until it does not.
std::vector<core::Vec2> slacken_waypoints(const std::vector<core::Vec2>& points,
                                          const std::vector<int>& sequence,
                                          const core::DistanceField& field,
                                          const CenterlineOptions& options) {
  std::vector<core::Vec2> via;
  for (int k : sequence) via.push_back(points[static_cast<std::size_t>(k)]);
  if (options.waypoint_slack > 0) {
    for (int round = 0; round < 30; ++round) {
      for (std::size_t s = 1; s + 1 < via.size(); ++s) {
        const core::Vec2 centre = points[static_cast<std::size_t>(sequence[s])];
        core::Vec2 v = 0.5 * (via[s - 1] + via[s + 1]) - centre;
        if (v.norm() > options.waypoint_slack) v *= options.waypoint_slack / v.norm();
        for (int shrink = 0; shrink < 6; ++shrink, v *= 0.5) {
          if (field.distance(centre + v) >= options.clearance_min) {
            via[s] = centre + v;
            break;
          }
        }
      }
    }
  }
  return via;
}

// Joins the legs between the (slackened) waypoints in visit order. What the legs share: the
// grid (a moved waypoint's cell is opened in it, for the legs after it too), the searches
// from each waypoint, and where the path must pass.
struct LegJoiner {
  SearchGrid& g;
  const LegSearches& legs;
  const Waypoints& w;
  const std::vector<int>& sequence;    // waypoint numbers in visit order, start to goal
  const std::vector<core::Vec2>& via;  // where the path passes each of them
  const core::DistanceField& field;
  const CenterlineOptions& options;

  // Each leg is shortened on its own so the path still passes through its waypoints.
  std::vector<core::Vec2> join() {
    std::vector<core::Vec2> joined = {via[0]};
    for (std::size_t s = 0; s + 1 < via.size(); ++s) {
      const std::vector<core::Vec2> shortened =
          shortcut(leg(s), field, options.clearance_preferred, g.grid->resolution());
      joined.insert(joined.end(), shortened.begin() + 1, shortened.end());
    }
    return joined;
  }

  // The grid path of leg s, from via[s] to via[s + 1]. The search from waypoint a (never the
  // goal: the goal is always last) holds the leg to b; a moved waypoint needs its own search.
  std::vector<core::Vec2> leg(std::size_t s) {
    const core::OccupancyGrid& grid = *g.grid;
    const int a = sequence[s], b = sequence[s + 1];
    const bool moved = (via[s] - w.points[static_cast<std::size_t>(a)]).norm() > 1e-9 ||
                       (via[s + 1] - w.points[static_cast<std::size_t>(b)]).norm() > 1e-9;
    Dijkstra own;
    int source_cell = w.cells[static_cast<std::size_t>(a)];
    int target_cell = w.cells[static_cast<std::size_t>(b)];
    const Dijkstra* search = &legs.from[static_cast<std::size_t>(a)];
    if (moved) {
      const Eigen::Vector2i ca = grid.cell_of(via[s]), cb = grid.cell_of(via[s + 1]);
      source_cell = g.id(ca.x(), ca.y());
      target_cell = g.id(cb.x(), cb.y());
      g.allowed[source_cell] = 1;
      g.allowed[target_cell] = 1;
      own = run_dijkstra(g, source_cell, options);
      search = &own;
    }
    // Walk the parents back from b, then turn round.
    std::vector<core::Vec2> path;
    for (int cell = target_cell; cell >= 0; cell = search->parent[cell]) {
      path.push_back(grid.cell_center(cell % g.width, cell / g.width));
    }
    if (search->dist[target_cell] == kInf) {
      throw NoPathError("centerline: no path from " + describe_waypoint(a, w.m) + " to " +
                        describe_waypoint(b, w.m));
    }
    std::reverse(path.begin(), path.end());
    if (path.size() < 2) path.push_back(via[s + 1]);  // a and b share a cell
    path.front() = via[s];
    path.back() = via[s + 1];
    return path;
  }
};

// Leave the start along the start heading and arrive along the goal heading (a straight
// lead of up to lead_length, shortened where an obstacle is near), so the duo does not
// have to turn on the spot at either end.
std::vector<core::Vec2> add_leads(const std::vector<core::Vec2>& joined,
                                  const std::vector<core::Vec2>& points,
                                  const core::Scenario& scenario, const core::DistanceField& field,
                                  const CenterlineOptions& options) {
  const double res = scenario.grid.resolution();
  const double h_start = scenario.start_left.phi, h_goal = scenario.goal_left.phi;
  auto lead = [&](const core::Vec2& from, const core::Vec2& dir) {
    for (double a = options.lead_length; a > 0.05; a *= 0.5) {
      const core::Vec2 p = from + a * dir;
      if (segment_clearance(field, from, p, res) >= options.clearance_min) return p;
    }
    return from;
  };
  const core::Vec2 lead_in = lead(points.front(), core::Vec2(std::cos(h_start), std::sin(h_start)));
  const core::Vec2 lead_out = lead(points.back(), -core::Vec2(std::cos(h_goal), std::sin(h_goal)));
  std::vector<core::Vec2> with_leads = {joined.front()};
  if ((lead_in - joined.front()).norm() > 1e-9) with_leads.push_back(lead_in);
  with_leads.insert(with_leads.end(), joined.begin() + 1, joined.end() - 1);
  if ((lead_out - joined.back()).norm() > 1e-9) with_leads.push_back(lead_out);
  with_leads.push_back(joined.back());
  return with_leads;
}

}  // namespace

void CenterlineOptions::validate() const {
  internal::require_positive("centerline", "clearance_min", clearance_min);
  internal::require_positive("centerline", "clearance_preferred", clearance_preferred);
  internal::require_positive("centerline", "corner_cut_max", corner_cut_max);
  if (!(waypoint_slack >= 0))
    throw std::invalid_argument("centerline: waypoint_slack must be >= 0");
  if (!(lead_length >= 0)) throw std::invalid_argument("centerline: lead_length must be >= 0");
  if (clearance_penalty < 0)
    throw std::invalid_argument("centerline: clearance_penalty must be >= 0");
  if (exact_order_max < 0 || exact_order_max > 16) {
    throw std::invalid_argument("centerline: exact_order_max must be in [0, 16]");
  }
  if (corner_rounds < 0) throw std::invalid_argument("centerline: corner_rounds must be >= 0");
}

double polyline_length(const std::vector<core::Vec2>& polyline) {
  double s = 0.0;
  for (std::size_t i = 1; i < polyline.size(); ++i) s += (polyline[i] - polyline[i - 1]).norm();
  return s;
}

Centerline build_centerline(const core::Scenario& scenario, const core::DistanceField& field,
                            const CenterlineOptions& options) {
  options.validate();
  SearchGrid g = make_search_grid(scenario.grid, field, options);
  const Waypoints w = locate_waypoints(scenario, g);
  const LegSearches legs = search_legs(g, w, options);
  // The visit order of the circles, between the fixed start (0) and goal (M+1).
  Centerline out;
  const std::vector<int> order = order_visits(legs.cost, options.exact_order_max);
  std::vector<int> sequence = {0};
  sequence.insert(sequence.end(), order.begin(), order.end());
  sequence.push_back(w.m + 1);
  for (int k : order) out.visit_order.push_back(k - 1);
  const std::vector<core::Vec2> via = slacken_waypoints(w.points, sequence, field, options);
  const std::vector<core::Vec2> joined =
      LegJoiner{g, legs, w, sequence, via, field, options}.join();
  out.polyline = round_corners(add_leads(joined, w.points, scenario, field, options), field,
                               options, scenario.grid.resolution());
  out.length = polyline_length(out.polyline);
  return out;
}

std::vector<core::Pose2> resample(const std::vector<core::Vec2>& polyline, int n,
                                  double start_heading, double goal_heading) {
  if (n < 2) throw std::invalid_argument("resample: need n >= 2, got " + std::to_string(n));
  if (polyline.size() < 2) throw std::invalid_argument("resample: polyline needs two points");
  std::vector<double> s = {0.0};
  for (std::size_t i = 1; i < polyline.size(); ++i)
    s.push_back(s.back() + (polyline[i] - polyline[i - 1]).norm());
  const double total = s.back();
  auto at = [&](double q) -> core::Vec2 {
    q = std::clamp(q, 0.0, total);
    const auto it = std::upper_bound(s.begin(), s.end(), q);
    const std::size_t k =
        std::min<std::size_t>(static_cast<std::size_t>(it - s.begin()), s.size() - 1);
    const std::size_t j = k == 0 ? 0 : k - 1;
    const double len = s[k] - s[j];
    const double f = len > 1e-12 ? (q - s[j]) / len : 0.0;
    return polyline[j] + f * (polyline[k] - polyline[j]);
  };
  const double spacing = total / (n - 1);
  std::vector<core::Pose2> out(static_cast<std::size_t>(n));
  double prev = start_heading;
  for (int i = 0; i < n; ++i) {
    const double q = i * spacing;
    const core::Vec2 p = at(q);
    double heading;
    if (i == 0) {
      heading = start_heading;
    } else {
      const core::Vec2 d = at(q + 0.5 * spacing) - at(q - 0.5 * spacing);
      heading = d.norm() > 1e-12 ? std::atan2(d.y(), d.x()) : prev;
      if (i == n - 1) heading = goal_heading;
      heading = prev + core::wrap_angle(heading - prev);  // unwrapped
    }
    out[static_cast<std::size_t>(i)] = {p.x(), p.y(), heading};
    prev = heading;
  }
  return out;
}

}  // namespace duo::planner

namespace duo::planner {

void smooth_headings(std::vector<core::Pose2>& poses, double window) {
  if (poses.size() < 3 || !(window > 0)) return;
  std::vector<double> arc(poses.size(), 0.0);
  for (std::size_t i = 1; i < poses.size(); ++i)
    arc[i] = arc[i - 1] + (poses[i].position() - poses[i - 1].position()).norm();
  const double first = poses.front().phi, last = poses.back().phi;
  for (int pass = 0; pass < 2; ++pass) {  // two box passes: a triangular average
    std::vector<double> src(poses.size());
    for (std::size_t i = 0; i < poses.size(); ++i) src[i] = poses[i].phi;
    std::size_t lo = 0, hi = 0;
    double sum = 0.0;
    for (std::size_t i = 0; i < poses.size(); ++i) {
      while (hi < poses.size() && arc[hi] <= arc[i] + 0.5 * window) sum += src[hi++];
      while (arc[lo] < arc[i] - 0.5 * window) sum -= src[lo++];
      poses[i].phi = sum / static_cast<double>(hi - lo);
    }
  }
  poses.front().phi = first;
  poses.back().phi = last;
}

}  // namespace duo::planner
