// Time charts: both formats written, the data and limits drawn, bad series refused by name.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "duo/core/chart.hpp"

namespace duo::core {
namespace {

namespace fs = std::filesystem;

std::string read(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

TimeChart sine_chart() {
  TimeChart c;
  c.title = "a sine";
  c.y_label = "torque [N m]";
  ChartSeries s{"sine", kLeftRobotColour, {}, {}, false};
  for (int k = 0; k <= 200; ++k) {
    s.t.push_back(0.05 * k);
    s.value.push_back(std::sin(0.05 * k));
  }
  c.series = {s};
  c.limits = {{"limit", 1.5}, {"", -1.5}};
  return c;
}

class Chart : public ::testing::Test {
 protected:
  void TearDown() override {
    for (const auto& f : files_) fs::remove(f);
  }
  fs::path file(const std::string& name) {
    files_.push_back(fs::temp_directory_path() / ("duo_core_chart_" + name));
    return files_.back();
  }
  std::vector<fs::path> files_;
};

TEST_F(Chart, WritesAPngAndAnSvg) {
  const fs::path png = file("sine.png"), svg = file("sine.Svg");
  plot_time_chart(sine_chart(), png);
  plot_time_chart(sine_chart(), svg);
  EXPECT_EQ(read(png).substr(0, 8), std::string("\x89PNG\r\n\x1a\n", 8));
  const std::string text = read(svg);
  EXPECT_NE(text.find("<svg"), std::string::npos);
  EXPECT_NE(text.find("</svg>"), std::string::npos);
}

TEST_F(Chart, DrawsTheSeriesAndTheLimits) {
  TimeChart empty = sine_chart();
  empty.series[0].t.clear();
  empty.series[0].value.clear();
  empty.limits.clear();
  const fs::path full = file("full.svg"), bare = file("bare.svg");
  plot_time_chart(sine_chart(), full);
  plot_time_chart(empty, bare);  // axes alone: a chart with nothing yet to show is still drawn
  EXPECT_GT(read(full).size(), read(bare).size() + 1000);
}

TEST_F(Chart, DrawsAConstantSeries) {
  TimeChart c = sine_chart();
  c.limits.clear();
  for (double& v : c.series[0].value) v = 0.0;  // a robot that never moved
  c.y_from_zero = true;
  const fs::path out = file("flat.svg");
  plot_time_chart(c, out);
  EXPECT_GT(fs::file_size(out), 1000u);
}

TEST_F(Chart, DrawsTheMarkersInsideTheTimeRangeOnly) {
  TimeChart inside = sine_chart(), outside = sine_chart();
  inside.markers = {{2.5, "1 in net"}, {6.0, "2 in net"}};
  inside.markers_name = "objects in the net";
  outside.markers = {{-3.0, "before"}, {42.0, "after"}};  // the series span [0, 10] s
  // PNGs: the same drawing gives the same bytes (an SVG numbers its surfaces).
  const fs::path plain = file("plain.png"), with = file("marked.png"), beyond = file("beyond.png");
  plot_time_chart(sine_chart(), plain);
  plot_time_chart(inside, with);
  plot_time_chart(outside, beyond);
  EXPECT_NE(read(with), read(plain));  // two lines, two labels, a legend entry
  EXPECT_EQ(read(beyond), read(plain));
  inside.markers[1].t = std::nan("");
  try {
    plot_time_chart(inside, file("nan_marker.png"));
    FAIL() << "a marker at NaN was drawn";
  } catch (const PlotError& e) {
    EXPECT_NE(std::string(e.what()).find("'2 in net'"), std::string::npos) << e.what();
  }
}

TEST_F(Chart, RefusesMismatchedOrNonFiniteSeriesAndUnknownExtensions) {
  TimeChart c = sine_chart();
  c.series[0].value.pop_back();
  try {
    plot_time_chart(c, file("bad.png"));
    FAIL() << "a series with fewer values than times was drawn";
  } catch (const PlotError& e) {
    EXPECT_NE(std::string(e.what()).find("'sine'"), std::string::npos) << e.what();
  }
  c = sine_chart();
  c.series[0].value[7] = std::nan("");
  EXPECT_THROW(plot_time_chart(c, file("nan.png")), PlotError);
  c = sine_chart();
  c.limits[0].value = INFINITY;
  EXPECT_THROW(plot_time_chart(c, file("inf.png")), PlotError);
  EXPECT_THROW(plot_time_chart(sine_chart(), file("sine.jpg")), PlotError);
  EXPECT_THROW(plot_time_chart(sine_chart(), "/nonexistent/dir/sine.png"), PlotError);
}

}  // namespace
}  // namespace duo::core
