#include "duo/planner/offset_profile.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <limits>
#include <numbers>
#include <stdexcept>
#include <string>

#include "duo/common/log.hpp"
#include "require.hpp"

namespace duo::planner {
namespace {

constexpr float kInf = std::numeric_limits<float>::infinity();
// Each offset moves by at most this many bins from one stage to the next. At a turn the
// obstacles and circles sweep across the normal line faster than the centerline advances,
// so one bin per stage (the nominal slope) is not always enough to keep clear of them;
// larger moves cost quadratically.
constexpr int kMaxMove = 12;
constexpr int kMoves = 2 * kMaxMove + 1;
// Where no profile gets through, a few stages are relaxed: a robot on an obstacle or a
// circle, or an obstacle on the chord, costs this instead of being forbidden, and the
// optimiser is left to repair the spot.
constexpr double kRelaxedPenalty = 10.0;
constexpr int kRelaxedHalfWidth = 5;  // stages either side of the one where the search died
constexpr int kRelaxRoundsMax = 20;
constexpr std::uint16_t kStay = kMaxMove * kMoves + kMaxMove;

// One stage of the search: a centerline pose and what each offset bin allows there.
struct Stage {
  std::size_t pose{0};              // index into the centerline
  double arc{0.0};                  // arc length at that pose [m]
  core::Vec2 c, t, n;               // position, tangent, normal (+90 degrees)
  std::vector<char> robot_ok;       // a robot may stand at bin i
  std::vector<char> on_circle;      // bin i is inside a circle
  std::vector<int> blocked_before;  // obstacle bins strictly below bin i (prefix count)
};

// Where the chord must span a circle: the stages at its closest approach (where the normal
// line passes through its centre, Eqs. 2-3's C_circle), and where the centre projects onto
// each of their normals.
struct SpanWindow {
  int circle{-1};
  int first{0}, last{-1};      // stage range, inclusive
  std::vector<double> across;  // per stage in the range [m]
};

std::vector<SpanWindow> span_windows(const std::vector<Stage>& stages,
                                     const std::vector<core::Circle>& circles,
                                     std::vector<int>* unspanned) {
  std::vector<SpanWindow> out;
  const int s = static_cast<int>(stages.size());
  for (std::size_t j = 0; j < circles.size(); ++j) {
    const core::Circle& circle = circles[j];
    int closest = 0;
    double best = std::numeric_limits<double>::infinity();
    for (int k = 0; k < s; ++k) {
      const double d = (circle.center - stages[static_cast<std::size_t>(k)].c).norm();
      if (d < best) best = d, closest = k;
    }
    auto cuts = [&](int k) {
      const Stage& st = stages[static_cast<std::size_t>(k)];
      return std::abs((circle.center - st.c).dot(st.t)) < circle.radius;
    };
    if (!cuts(closest)) {  // the closest approach is an end of the path, not a pass
      unspanned->push_back(static_cast<int>(j));
      continue;
    }
    SpanWindow w;
    w.circle = static_cast<int>(j);
    w.first = w.last = closest;
    // The stages on either side of the centre's projection: the chords there bracket it,
    // so the quadrilateral between them holds it (check 6). Elsewhere the robots only stay
    // outside the circle, which makes them go round it when they must.
    if (w.first > 0 && cuts(w.first - 1)) --w.first;
    if (w.last + 1 < s && cuts(w.last + 1)) ++w.last;
    for (int k = w.first; k <= w.last; ++k) {
      const Stage& st = stages[static_cast<std::size_t>(k)];
      w.across.push_back((circle.center - st.c).dot(st.n));
    }
    out.push_back(std::move(w));
  }
  return out;
}

class OffsetSearch {
 public:
  OffsetSearch(const std::vector<core::Pose2>& centerline, const core::DistanceField& field,
               const std::vector<core::Circle>& circles, const OffsetProfileOptions& o)
      : o_(o), k_(static_cast<int>(std::ceil(o.reach / o.bin))), b_(2 * k_ + 1) {
    build_stages(centerline, field, circles);
  }

  const std::vector<Stage>& stages() const { return stages_; }
  double offset(int bin) const { return (bin - k_) * o_.bin; }

  // Runs the search with the given span requirements. Returns the bins per stage, or the
  // first stage at which nothing was reachable.
  struct Result {
    std::vector<int> left, right;  // bins per stage; empty when failed
    int dead_stage{-1};
  };
  Result run(const std::vector<SpanWindow>& windows, const std::vector<char>& relaxed) const;

 private:
  // The bins each stage allows: the separation band (right = left - [sep_lo, sep_hi]) and
  // the span requirements (left >= lo_left, right <= hi_right).
  struct BinBounds {
    int sep_lo{0}, sep_hi{0};
    std::vector<int> lo_left, hi_right;
  };
  // The dynamic programme's tables over (left, right) bin pairs, cell a * b_ + b: the best
  // cost of a profile up to the previous and the current stage, the move into each cell at
  // every stage (for the trace back), and the first, separable half of the predecessor
  // search.
  struct Sweep {
    std::vector<float> prev, cur;
    std::vector<std::vector<std::uint16_t>> back;
    std::vector<float> row_best;
    std::vector<std::uint8_t> row_move;
  };
  using MoveCosts = std::array<float, kMoves>;

  void build_stages(const std::vector<core::Pose2>& centerline, const core::DistanceField& field,
                    const std::vector<core::Circle>& circles);
  BinBounds bin_bounds(const std::vector<SpanWindow>& windows) const;
  MoveCosts move_costs() const;
  void best_right_moves(const MoveCosts& move_cost, Sweep& sw) const;
  bool advance(std::size_t s, bool soft, const BinBounds& bounds, const MoveCosts& move_cost,
               Sweep& sw) const;
  Result trace_back(const Sweep& sw) const;
  double preferred(std::size_t stage) const {
    const double f = stages_.back().arc > 0 ? stages_[stage].arc / stages_.back().arc : 0.0;
    return (1.0 - f) * o_.half_separation_start + f * o_.half_separation_goal;
  }

  const OffsetProfileOptions& o_;
  int k_, b_;
  std::vector<Stage> stages_;
};

void OffsetSearch::build_stages(const std::vector<core::Pose2>& centerline,
                                const core::DistanceField& field,
                                const std::vector<core::Circle>& circles) {
  std::vector<double> arc(centerline.size(), 0.0);
  for (std::size_t i = 1; i < centerline.size(); ++i) {
    arc[i] = arc[i - 1] + (centerline[i].position() - centerline[i - 1].position()).norm();
  }
  // One stage every bin / slope metres, so that one bin per stage is the slope.
  const double spacing = o_.bin / o_.slope;
  std::vector<std::size_t> picks{0};
  for (std::size_t i = 1; i + 1 < centerline.size(); ++i) {
    if (arc[i] - arc[picks.back()] >= spacing) picks.push_back(i);
  }
  if (centerline.size() > 1) picks.push_back(centerline.size() - 1);
  for (std::size_t p : picks) {
    Stage st;
    st.pose = p;
    st.arc = arc[p];
    st.c = centerline[p].position();
    st.t = core::Vec2(std::cos(centerline[p].phi), std::sin(centerline[p].phi));
    st.n = core::Vec2(-st.t.y(), st.t.x());
    st.robot_ok.assign(static_cast<std::size_t>(b_), 0);
    st.on_circle.assign(static_cast<std::size_t>(b_), 0);
    st.blocked_before.assign(static_cast<std::size_t>(b_) + 1, 0);
    for (int i = 0; i < b_; ++i) {
      const core::Vec2 q = st.c + offset(i) * st.n;
      const double clearance = field.distance(q);
      bool inside = false;
      for (const core::Circle& circle : circles) {
        if ((q - circle.center).norm() < circle.radius + o_.circle_pad) inside = true;
      }
      st.robot_ok[static_cast<std::size_t>(i)] = clearance >= o_.robot_clearance && !inside;
      st.on_circle[static_cast<std::size_t>(i)] = inside;
      st.blocked_before[static_cast<std::size_t>(i) + 1] =
          st.blocked_before[static_cast<std::size_t>(i)] + (clearance < o_.chord_clearance ? 1 : 0);
    }
    stages_.push_back(std::move(st));
  }
}

// Every stage in turn: the best profile into each bin pair from the stage before. The costs
// are floats (the tables are b_^2 per stage, kept for the trace back).
OffsetSearch::Result OffsetSearch::run(const std::vector<SpanWindow>& windows,
                                       const std::vector<char>& relaxed) const {
  const std::size_t cells = static_cast<std::size_t>(b_) * static_cast<std::size_t>(b_);
  const BinBounds bounds = bin_bounds(windows);
  const MoveCosts move_cost = move_costs();
  Sweep sw;
  sw.prev.assign(cells, kInf);
  sw.cur.assign(cells, kInf);
  sw.back.assign(stages_.size(), std::vector<std::uint16_t>(cells, kStay));
  sw.row_best.assign(cells, kInf);
  sw.row_move.assign(cells, kMaxMove);
  for (std::size_t s = 0; s < stages_.size(); ++s) {
    if (!advance(s, relaxed[s] != 0, bounds, move_cost, sw)) {
      Result result;
      result.dead_stage = static_cast<int>(s);
      return result;
    }
    std::swap(sw.prev, sw.cur);
  }
  return trace_back(sw);
}

OffsetSearch::BinBounds OffsetSearch::bin_bounds(const std::vector<SpanWindow>& windows) const {
  BinBounds bounds;
  bounds.sep_lo = static_cast<int>(std::ceil(o_.separation_min / o_.bin - 1e-9));
  bounds.sep_hi = static_cast<int>(std::floor(o_.separation_max / o_.bin + 1e-9));
  // Per stage, the bin bounds the span requirements impose: left >= lo_left, right <= hi_right.
  bounds.lo_left.assign(stages_.size(), 0);
  bounds.hi_right.assign(stages_.size(), b_ - 1);
  for (const SpanWindow& w : windows) {
    for (int k = w.first; k <= w.last; ++k) {
      const std::size_t sk = static_cast<std::size_t>(k);
      const double across = w.across[static_cast<std::size_t>(k - w.first)];
      const int above =
          static_cast<int>(std::floor(across / o_.bin)) + k_ + 1;  // first bin > across
      const int below = static_cast<int>(std::ceil(across / o_.bin)) + k_ - 1;  // last bin < across
      bounds.lo_left[sk] = std::max(bounds.lo_left[sk], above);
      bounds.hi_right[sk] = std::min(bounds.hi_right[sk], below);
    }
  }
  return bounds;
}

// A move of m bins between stages costs move_weight m^2, by the move's index m + kMaxMove.
OffsetSearch::MoveCosts OffsetSearch::move_costs() const {
  MoveCosts move_cost{};
  for (int m = -kMaxMove; m <= kMaxMove; ++m) {
    move_cost[static_cast<std::size_t>(m + kMaxMove)] = static_cast<float>(o_.move_weight * m * m);
  }
  return move_cost;
}

// The best predecessor is separable: first the right offset's move within each row of the
// left offset (here), then the left offset's move (in advance): 2 x 25 candidates instead of
// 625.
void OffsetSearch::best_right_moves(const MoveCosts& move_cost, Sweep& sw) const {
  for (int pa = 0; pa < b_; ++pa) {
    for (int b = 0; b < b_; ++b) {
      float best = kInf;
      std::uint8_t arg = kMaxMove;
      for (int db = -kMaxMove; db <= kMaxMove; ++db) {
        const int pb = b + db;
        if (pb < 0 || pb >= b_) continue;
        const float v = sw.prev[static_cast<std::size_t>(pa) * b_ + pb] +
                        move_cost[static_cast<std::size_t>(db + kMaxMove)];
        if (v < best) best = v, arg = static_cast<std::uint8_t>(db + kMaxMove);
      }
      sw.row_best[static_cast<std::size_t>(pa) * b_ + b] = best;
      sw.row_move[static_cast<std::size_t>(pa) * b_ + b] = arg;
    }
  }
}

// Fills sw.cur and sw.back[s] for stage s from sw.prev: each allowed pair costs its distance
// from the preferred offsets (Eq. 1) over the stage's length, plus the best predecessor and
// its move. A relaxed (soft) stage allows every pair in the band, at a penalty for what it
// stands on. Returns false when no pair is reachable: the search dies here.
bool OffsetSearch::advance(std::size_t s, bool soft, const BinBounds& bounds,
                           const MoveCosts& move_cost, Sweep& sw) const {
  const double end_weight = 1e4;
  const double l0 = o_.half_separation_start, l1 = o_.half_separation_goal;
  const Stage& st = stages_[s];
  const double l = preferred(s);
  const double ds = s == 0 ? o_.bin / o_.slope : st.arc - stages_[s - 1].arc;
  std::fill(sw.cur.begin(), sw.cur.end(), kInf);
  if (s > 0) best_right_moves(move_cost, sw);
  bool any = false;
  for (int a = std::max(bounds.lo_left[s], 0); a < b_; ++a) {
    const bool a_ok = st.robot_ok[static_cast<std::size_t>(a)];
    if (!a_ok && !soft) continue;
    const double oa = offset(a);
    const int b_hi = std::min(bounds.hi_right[s], a - bounds.sep_lo);
    for (int b = std::max(0, a - bounds.sep_hi); b <= b_hi; ++b) {
      const bool b_ok = st.robot_ok[static_cast<std::size_t>(b)];
      const bool chord_ok = st.blocked_before[static_cast<std::size_t>(a) + 1] ==
                            st.blocked_before[static_cast<std::size_t>(b)];
      // A robot on something, or an obstacle on the chord.
      if (!soft && (!b_ok || !chord_ok)) continue;
      const double ob = offset(b);
      double here = ds * ((oa - l) * (oa - l) + (ob + l) * (ob + l));
      if (soft) {
        // Standing on an object is much worse than grazing an obstacle's margin: the one
        // loses the object, the other is what the optimiser repairs best.
        const int circles_hit =
            st.on_circle[static_cast<std::size_t>(a)] + st.on_circle[static_cast<std::size_t>(b)];
        here += kRelaxedPenalty *
                ((a_ok ? 0 : 1) + (b_ok ? 0 : 1) + (chord_ok ? 0 : 1) + 10 * circles_hit);
      }
      if (st.arc <= o_.hold_ends) {
        here += end_weight * ((oa - l0) * (oa - l0) + (ob + l0) * (ob + l0));
      }
      if (st.arc >= stages_.back().arc - o_.hold_ends) {
        here += end_weight * ((oa - l1) * (oa - l1) + (ob + l1) * (ob + l1));
      }
      // The left offset's move, on top of the best right move of its row.
      float best = s == 0 ? 0.0f : kInf;
      std::uint16_t code = kStay;
      if (s > 0) {
        for (int da = -kMaxMove; da <= kMaxMove; ++da) {
          const int pa = a + da;
          if (pa < 0 || pa >= b_) continue;
          const std::size_t via = static_cast<std::size_t>(pa) * b_ + b;
          const float v = sw.row_best[via] + move_cost[static_cast<std::size_t>(da + kMaxMove)];
          if (v < best) {
            best = v;
            code = static_cast<std::uint16_t>((da + kMaxMove) * kMoves + sw.row_move[via]);
          }
        }
      }
      if (best == kInf) continue;
      const std::size_t cell = static_cast<std::size_t>(a) * b_ + b;
      sw.cur[cell] = best + static_cast<float>(here);
      sw.back[s][cell] = code;
      any = true;
    }
  }
  return any;
}

// The cheapest pair at the last stage, and the moves back from it to the first.
OffsetSearch::Result OffsetSearch::trace_back(const Sweep& sw) const {
  Result result;
  const std::vector<float>& last = sw.prev;  // run() swapped the last stage in
  const std::size_t end =
      static_cast<std::size_t>(std::min_element(last.begin(), last.end()) - last.begin());
  int a = static_cast<int>(end) / b_, b = static_cast<int>(end) % b_;
  result.left.assign(stages_.size(), 0);
  result.right.assign(stages_.size(), 0);
  for (std::size_t s = stages_.size(); s-- > 0;) {
    result.left[s] = a;
    result.right[s] = b;
    const std::uint16_t code = sw.back[s][static_cast<std::size_t>(a) * b_ + b];
    a += code / kMoves - kMaxMove;
    b += code % kMoves - kMaxMove;
  }
  return result;
}

// Runs the search, and where it dies, first drops the requirement of each circle whose
// window holds that stage (recorded in profile->unspanned, for the cover detour); where none
// does, relaxes the stages around it (profile->relaxed_spots). Gives up (nullopt) after
// kRelaxRoundsMax rounds.
std::optional<OffsetSearch::Result> search_until_through(const OffsetSearch& search,
                                                         const std::vector<core::Circle>& circles,
                                                         OffsetProfile* profile) {
  std::vector<SpanWindow> windows = span_windows(search.stages(), circles, &profile->unspanned);
  std::vector<char> relaxed(search.stages().size(), 0);
  OffsetSearch::Result r = search.run(windows, relaxed);
  for (int round = 0; r.left.empty(); ++round) {
    const Stage& st = search.stages()[static_cast<std::size_t>(r.dead_stage)];
    if (round == kRelaxRoundsMax) {
      duo::log::get("planner")->debug(
          "offset profile: the duo fits nowhere near ({:.2f}, {:.2f}), {:.2f} m along", st.c.x(),
          st.c.y(), st.arc);
      return std::nullopt;
    }
    const auto before = windows.size();
    std::erase_if(windows, [&](const SpanWindow& w) {
      const bool blamed = w.first <= r.dead_stage + 1 && r.dead_stage <= w.last + 1;
      if (blamed) profile->unspanned.push_back(w.circle);
      return blamed;
    });
    if (windows.size() == before) {
      const int lo = std::max(0, r.dead_stage - kRelaxedHalfWidth);
      const int hi =
          std::min(static_cast<int>(relaxed.size()) - 1, r.dead_stage + kRelaxedHalfWidth);
      for (int k = lo; k <= hi; ++k) relaxed[static_cast<std::size_t>(k)] = 1;
      ++profile->relaxed_spots;
      duo::log::get("planner")->debug(
          "offset profile: relaxed near ({:.2f}, {:.2f}), {:.2f} m along", st.c.x(), st.c.y(),
          st.arc);
    }
    r = search.run(windows, relaxed);
  }
  std::sort(profile->unspanned.begin(), profile->unspanned.end());
  return r;
}

// Offsets at every pose from the search's bins: linear in arc length between stages.
void interpolate_offsets(const std::vector<core::Pose2>& centerline, const OffsetSearch& search,
                         const OffsetSearch::Result& r, OffsetProfile* profile) {
  const std::vector<Stage>& stages = search.stages();
  profile->left.resize(centerline.size());
  profile->right.resize(centerline.size());
  std::size_t s = 0;
  double arc = 0.0;
  for (std::size_t i = 0; i < centerline.size(); ++i) {
    if (i > 0) arc += (centerline[i].position() - centerline[i - 1].position()).norm();
    while (s + 2 < stages.size() && stages[s + 1].arc <= arc) ++s;
    const double a0 = stages[s].arc, a1 = stages[std::min(s + 1, stages.size() - 1)].arc;
    const double f = a1 > a0 ? std::clamp((arc - a0) / (a1 - a0), 0.0, 1.0) : 0.0;
    const std::size_t s1 = std::min(s + 1, stages.size() - 1);
    profile->left[i] = (1 - f) * search.offset(r.left[s]) + f * search.offset(r.left[s1]);
    profile->right[i] = (1 - f) * search.offset(r.right[s]) + f * search.offset(r.right[s1]);
  }
}

// The grid's offsets change slope abruptly at stage boundaries, which would turn a robot
// by atan(slope) in one point; a triangular average (two box passes) over +-smoothing
// rounds those corners and moves no offset by more than a bin or two.
void smooth_offsets(const std::vector<core::Pose2>& centerline, double smoothing,
                    OffsetProfile* profile) {
  std::vector<double> arcs(centerline.size(), 0.0);
  for (std::size_t i = 1; i < centerline.size(); ++i) {
    arcs[i] = arcs[i - 1] + (centerline[i].position() - centerline[i - 1].position()).norm();
  }
  auto box = [&](std::vector<double>& v) {
    const std::vector<double> src = v;
    std::size_t lo = 0, hi = 0;
    double sum = 0.0;
    for (std::size_t i = 0; i < src.size(); ++i) {
      while (hi < src.size() && arcs[hi] <= arcs[i] + 0.5 * smoothing) sum += src[hi++];
      while (arcs[lo] < arcs[i] - 0.5 * smoothing) sum -= src[lo++];
      v[i] = sum / static_cast<double>(hi - lo);
    }
  };
  for (std::vector<double>* v : {&profile->left, &profile->right}) {
    const double first = v->front(), last = v->back();
    box(*v);
    box(*v);
    v->front() = first;  // the ends stay the scenario's
    v->back() = last;
  }
}

}  // namespace

void OffsetProfileOptions::validate() const {
  internal::require_positive("offset profile", "bin", bin);
  internal::require_positive("offset profile", "slope", slope);
  internal::require_positive("offset profile", "reach", reach);
  internal::require_positive("offset profile", "separation_min", separation_min);
  internal::require_positive("offset profile", "separation_max", separation_max);
  internal::require_positive("offset profile", "half_separation_start", half_separation_start);
  internal::require_positive("offset profile", "half_separation_goal", half_separation_goal);
  if (separation_max < separation_min) {
    throw std::invalid_argument("offset profile: separation_max is below separation_min");
  }
  if (!(circle_pad >= 0) || !(move_weight >= 0) || !std::isfinite(robot_clearance) ||
      !std::isfinite(chord_clearance)) {
    throw std::invalid_argument(
        "offset profile: circle_pad, move_weight and clearances must be finite, >= 0");
  }
}

std::optional<OffsetProfile> plan_offsets(const std::vector<core::Pose2>& centerline,
                                          const core::DistanceField& field,
                                          const std::vector<core::Circle>& circles,
                                          const OffsetProfileOptions& options) {
  options.validate();
  if (centerline.size() < 2) {
    throw std::invalid_argument("offset profile: the centerline needs 2 poses");
  }
  const OffsetSearch search(centerline, field, circles, options);
  OffsetProfile profile;
  const std::optional<OffsetSearch::Result> r = search_until_through(search, circles, &profile);
  if (!r) return std::nullopt;
  interpolate_offsets(centerline, search, *r, &profile);
  if (options.smoothing > 0) smooth_offsets(centerline, options.smoothing, &profile);
  return profile;
}

void set_headings_from_motion(RobotPath& path, double start_phi, double end_phi, double lookahead) {
  const std::size_t n = path.size();
  if (n == 0) return;
  // The direction of motion from each point to the first point `lookahead` ahead (NaN when
  // the robot stands still to the end).
  std::vector<double> direction(n, std::numeric_limits<double>::quiet_NaN());
  std::vector<double> travel(n, 0.0);
  for (std::size_t i = 1, j = 1; i < n; ++i) {
    j = std::max(j, i + 1);
    while (j < n && (path[j].head<2>() - path[i].head<2>()).norm() < lookahead) ++j;
    if (j < n) {
      const core::Vec2 d = path[j].head<2>() - path[i].head<2>();
      direction[i] = std::atan2(d.y(), d.x());
    }
    travel[i] = (path[i].head<2>() - path[i - 1].head<2>()).norm();
  }
  // Forwards (0) or backwards (1) at each moving point: a two-state shortest path whose cost
  // is the turning it takes (plus a little per metre backwards), from the start heading to
  // the end heading. A greedy choice (the nearer of the two) keeps a robot reversing after
  // one cusp for the rest of the path; this one turns it round where that is cheapest.
  constexpr double kReversePerMetre = 1.0;  // [rad of turning per metre driven backwards]
  std::vector<std::array<std::uint8_t, 2>> from(n, {0, 1});
  std::array<double, 2> last_cost{0.0, std::numeric_limits<double>::infinity()};
  std::array<double, 2> last_heading{start_phi, start_phi};
  std::vector<std::size_t> moving;
  for (std::size_t i = 1; i < n; ++i) {
    if (std::isnan(direction[i])) continue;
    std::array<double, 2> c{}, heading{};
    for (int s = 0; s < 2; ++s) {
      const double h = direction[i] + s * std::numbers::pi;
      double best = std::numeric_limits<double>::infinity();
      for (int p = 0; p < 2; ++p) {
        const double v = last_cost[static_cast<std::size_t>(p)] +
                         std::abs(core::wrap_angle(h - last_heading[static_cast<std::size_t>(p)]));
        if (v < best) best = v, from[i][static_cast<std::size_t>(s)] = static_cast<std::uint8_t>(p);
      }
      c[static_cast<std::size_t>(s)] = best + (s == 1 ? kReversePerMetre * travel[i] : 0.0);
      heading[static_cast<std::size_t>(s)] = h;
    }
    last_cost = c;
    last_heading = heading;
    moving.push_back(i);
  }
  std::vector<int> state(n, 0);
  if (!moving.empty()) {
    int s = 0;
    double best = std::numeric_limits<double>::infinity();
    for (int e = 0; e < 2; ++e) {
      const double h = direction[moving.back()] + e * std::numbers::pi;
      const double v =
          last_cost[static_cast<std::size_t>(e)] + std::abs(core::wrap_angle(end_phi - h));
      if (v < best) best = v, s = e;
    }
    for (std::size_t k = moving.size(); k-- > 0;) {
      state[moving[k]] = s;
      s = from[moving[k]][static_cast<std::size_t>(s)];
    }
  }
  double phi = start_phi;
  path[0][2] = phi;  // point 0 keeps the start heading
  for (std::size_t i = 1; i < n; ++i) {
    if (!std::isnan(direction[i]))
      phi += core::wrap_angle(direction[i] + state[i] * std::numbers::pi - phi);
    path[i][2] = phi;  // standing still: the last heading
  }
}

DuoPath place_robots(const std::vector<core::Pose2>& centerline,
                     const std::vector<core::Circle>& circles, const OffsetProfile& profile,
                     double start_left_phi, double start_right_phi, double end_left_phi,
                     double end_right_phi) {
  if (profile.left.size() != centerline.size() || profile.right.size() != centerline.size()) {
    throw std::invalid_argument("place_robots: the profile and the centerline differ in length");
  }
  auto place = [&](const std::vector<double>& offsets, double start_phi, double end_phi) {
    RobotPath p(centerline.size());
    for (std::size_t i = 0; i < centerline.size(); ++i) {
      const core::Pose2& c = centerline[i];
      const core::Vec2 n(-std::sin(c.phi), std::cos(c.phi));
      core::Vec2 q = c.position() + offsets[i] * n;
      // The smoothing may cut a corner round a circle: push such a point back to its rim.
      for (const core::Circle& circle : circles) {
        const core::Vec2 v = q - circle.center;
        if (v.norm() < circle.radius && v.norm() > 1e-9)
          q = circle.center + v * (circle.radius / v.norm());
      }
      p[i] = State(q.x(), q.y(), 0.0);
    }
    set_headings_from_motion(p, start_phi, end_phi, kHeadingLookahead);
    return p;
  };
  return DuoPath{place(profile.left, start_left_phi, end_left_phi),
                 place(profile.right, start_right_phi, end_right_phi)};
}

}  // namespace duo::planner
