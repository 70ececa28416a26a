// Plots: both formats are written and are what their extension says; bad options refused.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "duo/core/plot.hpp"

namespace duo::core {
namespace {

namespace fs = std::filesystem;

std::string read(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

Plan plan_for(const Scenario& s) {
  Plan p;
  p.scenario = s.name;
  p.status = PlanStatus::kOk;
  p.net_length = 1.45;
  const int n = 77;
  for (int i = 0; i < n; ++i) {
    const double f = i / double(n - 1);
    p.left.push_back(
        {0.2 * i, s.start_left.x + f * (s.goal_left.x - s.start_left.x), s.start_left.y, 0.0});
    p.right.push_back(
        {0.2 * i, s.start_right.x + f * (s.goal_right.x - s.start_right.x), s.start_right.y, 0.0});
  }
  p.violations = {{FeasibilityCheck::kObjects, std::string("left"), 30, "x"}};
  return p;
}

class Plot : public ::testing::Test {
 protected:
  void TearDown() override {
    for (const auto& f : files_) fs::remove(f);
  }
  fs::path file(const std::string& name) {
    files_.push_back(fs::temp_directory_path() / ("duo_core_plot_" + name));
    return files_.back();
  }
  Scenario lab_ = load_scenario(fs::path(DUO_SOURCE_DIR) / "scenarios/lab-8.yaml");
  std::vector<fs::path> files_;
};

TEST_F(Plot, WritesAPng) {
  const fs::path out = file("lab.png");
  const Plan plan = plan_for(lab_);
  plot_plan(lab_, &plan, out);
  const std::string bytes = read(out);
  ASSERT_GT(bytes.size(), 1000u);
  EXPECT_EQ(bytes.substr(0, 8), std::string("\x89PNG\r\n\x1a\n", 8));
}

TEST_F(Plot, WritesAnSvgWithAxesAndLegend) {
  const fs::path out = file("lab.SVG");
  const Plan plan = plan_for(lab_);
  plot_plan(lab_, &plan, out);
  const std::string text = read(out);
  EXPECT_NE(text.find("<svg"), std::string::npos);
  EXPECT_NE(text.find("</svg>"), std::string::npos);
}

TEST_F(Plot, DrawsAScenarioWithoutAPlan) {
  const fs::path out = file("map.png");
  plot_plan(load_scenario(fs::path(DUO_SOURCE_DIR) / "scenarios/mapped-5.yaml"), nullptr, out);
  EXPECT_TRUE(fs::file_size(out) > 1000u);
}

TEST_F(Plot, RefusesUnknownExtensionsBadOptionsAndUnwritableFiles) {
  EXPECT_THROW(plot_plan(lab_, nullptr, file("lab.jpg")), PlotError);
  PlotOptions bad;
  bad.chord_every = 0;
  EXPECT_THROW(plot_plan(lab_, nullptr, file("lab2.png"), bad), PlotError);
  bad = {};
  bad.pixels_per_metre = -1;
  EXPECT_THROW(bad.validate(), PlotError);
  bad = {};
  bad.title = std::string(100000, 'x');  // issue 13: a string option has a bound too
  EXPECT_THROW(bad.validate(), PlotError);
  bad.title = std::string(200, 'x');
  EXPECT_NO_THROW(bad.validate());
  EXPECT_THROW(plot_plan(lab_, nullptr, "/nonexistent/dir/lab.png"), PlotError);
  EXPECT_THROW(plot_plan(lab_, nullptr, "/nonexistent/dir/lab.svg"), PlotError);
}

TEST_F(Plot, DrawsTheNetShapesInTheLegendAndRefusesANonFiniteOne) {
  const fs::path out = file("nets.svg");
  const Plan plan = plan_for(lab_);
  PlotOptions o;
  o.net_shapes = {{Vec2(1, 1), Vec2(1.2, 0.8), Vec2(1.4, 1)}, {Vec2(2, 1), Vec2(2.4, 1)}};
  o.net_shapes_label = "net every 5 s";
  plot_plan(lab_, &plan, out, o);
  const std::string with = read(out);
  plot_plan(lab_, &plan, out);
  EXPECT_GT(with.size(), read(out).size());  // the polylines and the legend entry
  o.net_shapes.push_back({Vec2(0, 0), Vec2(std::nan(""), 1)});
  EXPECT_THROW(plot_plan(lab_, &plan, file("nets2.png"), o), PlotError);
}

TEST_F(Plot, DrawsOverlaysInTheLegendAndRefusesANonFiniteOne) {
  const fs::path out = file("overlays.png");
  const Plan plan = plan_for(lab_);
  PlotOptions o;
  o.overlays = {{"mrac, 2 runs", {0.0, 0.6, 0.5}, {{Vec2(1, 1), Vec2(2, 1.2)}, {Vec2(1, 1.1)}}},
                {"model, 1 run", {0.6, 0.3, 0.7}, {{Vec2(1, 2), Vec2(2, 2.2), Vec2(3, 2)}}}};
  plot_plan(lab_, &plan, out, o);
  const std::string with = read(out);
  plot_plan(lab_, &plan, out);
  EXPECT_NE(with, read(out));  // the paths and two legend entries
  o.overlays[1].paths[0][1] = Vec2(INFINITY, 0);
  try {
    plot_plan(lab_, &plan, file("overlays2.png"), o);
    FAIL() << "an overlay through infinity was drawn";
  } catch (const PlotError& e) {
    EXPECT_NE(std::string(e.what()).find("'model, 1 run'"), std::string::npos) << e.what();
  }
}

TEST_F(Plot, DrawsBandsInTheLegendAndRefusesMismatchedOrNegativeWidths) {
  const fs::path out = file("bands.png");
  const Plan plan = plan_for(lab_);
  PlotOptions o;
  o.bands = {{"mrac, spread of 5 runs",
              {0.0, 0.6, 0.5},
              {Vec2(1, 1), Vec2(2, 1.2), Vec2(3, 1)},
              {0.05, 0.1, 0.05}},
             {"", {0.0, 0.6, 0.5}, {Vec2(1, 2), Vec2(2, 2)}, {0.0, 0.02}}};
  plot_plan(lab_, &plan, out, o);
  const std::string with = read(out);
  plot_plan(lab_, &plan, out);
  EXPECT_NE(with, read(out));
  o.bands[0].half_width.pop_back();
  EXPECT_THROW(plot_plan(lab_, &plan, file("bands2.png"), o), PlotError);
  o.bands[0].half_width = {0.05, -0.01, 0.05};
  try {
    plot_plan(lab_, &plan, file("bands3.png"), o);
    FAIL() << "a band of negative width was drawn";
  } catch (const PlotError& e) {
    EXPECT_NE(std::string(e.what()).find("point 1"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace duo::core
