#pragma once
// Line charts against time (a mission's tracking error, its wheel torques): series of
// (t, value) points, horizontal limit lines, axes with units, a legend and a title. Drawn
// with cairo like plot.hpp, SVG or PNG by the file's extension.

#include <filesystem>
#include <string>
#include <vector>

#include "duo/core/plot.hpp"  // PlotError, ChartColour and the robots' colours

namespace duo::core {

struct ChartSeries {
  std::string name;  // the legend's text
  ChartColour colour;
  std::vector<double> t, value;  // the same length
  bool dashed{false};
};

//! A horizontal line at `value` (a saturation limit, a bound), named in the legend (an empty
//! name leaves it out: the second line of a +- pair).
struct ChartLimit {
  std::string name;
  double value{0};
  ChartColour colour{0.45, 0.45, 0.45};
};

//! A vertical line at time `t` with a short label at its top (an event: the third object
//! entering the net). Markers outside the series' time range are not drawn.
struct ChartMarker {
  double t{0};
  std::string label;
  ChartColour colour{0.85, 0.45, 0.05};
};

struct TimeChart {
  std::string title;
  std::string x_label{"time [s]"};
  std::string y_label;  // with its unit, "error [m]"
  std::vector<ChartSeries> series;
  std::vector<ChartLimit> limits;
  std::vector<ChartMarker> markers;
  std::string markers_name;  // the markers' legend entry; empty: none
  bool y_from_zero{false};   // the value axis starts at 0 (an error, a distance)
};

//! Draws the chart to `out` (".svg" or ".png", any case). Throws PlotError naming what is
//! wrong: an unknown extension, a series whose t and value differ in length, a non-finite
//! number (a marker's time too), an unwritable file.
void plot_time_chart(const TimeChart& chart, const std::filesystem::path& out);

}  // namespace duo::core
