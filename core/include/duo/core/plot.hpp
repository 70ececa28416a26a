#pragma once
// Pictures of a task and its plan, like the paper's Figs. 2, 4 and 7: the map and its
// obstacles, the object circles and objects, both trajectories, the net chord every k steps,
// start and goal poses, axes in metres and a legend. Drawn with cairo (SVG or PNG by the
// file's extension).

#include <filesystem>
#include <stdexcept>
#include <string>
#include <vector>

#include "duo/core/geometry.hpp"
#include "duo/core/plan.hpp"
#include "duo/core/scenario.hpp"

namespace duo::core {

//! A plot that cannot be made (bad options, unknown extension, unwritable file).
class PlotError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

struct ChartColour {
  double r{0}, g{0}, b{0};  // each in [0, 1]
};

//! Each robot's colour in every picture: the map plots' trajectories and the charts.
inline constexpr ChartColour kLeftRobotColour{0.10, 0.35, 0.80};
inline constexpr ChartColour kRightRobotColour{0.80, 0.15, 0.25};

//! Paths drawn over the map in one colour, under one legend entry: the driven paths of
//! several runs over the plan they followed (`duo demo --compare`, `--runs K`).
struct PathOverlay {
  std::string label;
  ChartColour colour;
  std::vector<std::vector<Vec2>> paths;
};

//! A ribbon along a path: at each point, `half_width` to either side of it across the path's
//! direction, filled (the spread of repeated runs, Fig. 8). An empty label leaves it out of
//! the legend (the second robot's ribbon of one entry).
struct PathBand {
  std::string label;
  ChartColour colour;
  std::vector<Vec2> centre;
  std::vector<double> half_width;  // [m], one per centre point, >= 0
};

struct PlotOptions {
  int chord_every{10};           // draw the net chord left_i -- right_i every k points
  double pixels_per_metre{120};  // scale of the map area [px/m] (SVG: points per metre)
  bool show_circles{true};       // the merged object circles (with the safety margin)
  bool show_robots{true};        // robot footprints at start and goal
  std::string title;             // empty: "<scenario> - <status>, net <length> m"
  // The net as it really lay (the simulator's links), drawn over the plan: one polyline per
  // instant, from the left robot to the right one. Empty: none (a plan has no net shape).
  std::vector<std::vector<Vec2>> net_shapes;
  std::string net_shapes_label{"net"};  // its legend entry, e.g. "net every 5 s"
  std::vector<PathOverlay> overlays;    // drawn thin over the plan, each in the legend
  std::vector<PathBand> bands;          // drawn under the overlays

  //! Throws PlotError naming the bad option.
  void validate() const;
};

//! Draws the scenario and, when `plan` is not null, its trajectories. The format follows the
//! extension of `out`: ".svg" or ".png" (any case). Throws PlotError.
void plot_plan(const Scenario& scenario, const Plan* plan, const std::filesystem::path& out,
               const PlotOptions& options = {});

}  // namespace duo::core
