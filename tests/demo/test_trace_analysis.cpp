// The trace's meaning for the report: tracking error at the same instant, the executed plan,
// and reading the file (header, cut-short last line). The reference and the delivered rule are
// the mission's (tests/mission).
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "demo/trace_analysis.hpp"
#include "duo/core/plot.hpp"
#include "duo/mission/tracking.hpp"

namespace duo::cli::demo {
namespace {

namespace fs = std::filesystem;

core::Trajectory line_x(double x0, double x1, double y, double duration, int points) {
  core::Trajectory t;
  for (int i = 0; i < points; ++i) {
    const double s = static_cast<double>(i) / (points - 1);
    t.push_back({s * duration, x0 + s * (x1 - x0), y, 0.0});
  }
  return t;
}

TEST(DemoTraceTest, TrackingErrorComparesAtTheSameInstantOfPlanTime) {
  const auto ref = line_x(0.0, 1.0, 0.0, 10.0, 11);
  Trace trace;
  // The simulator started 4 s before the plan: plan time = t - 4. The left robot runs 0.5 s
  // late (0.05 m behind), the right one is 0.03 m to the side, and samples outside the
  // mission (before its start) are ignored even though they are far off.
  for (int i = 0; i <= 700; ++i) {
    const double t = i * 0.02;
    const double plan_t = t - 4.0;
    TraceSample s;
    s.t = t;
    s.left = {duo::mission::reference_position(ref, plan_t - 0.5).x(), 0.0, 0.0};
    s.right = {duo::mission::reference_position(ref, plan_t).x(), 0.03, 0.0};
    if (plan_t < 0) s.right.y = 5.0;
    trace.samples.push_back(s);
  }
  const auto right = tracking_error(trace, false, ref, 4.0, 10.0);
  EXPECT_NEAR(right.rms_m, 0.03, 1e-9);
  EXPECT_NEAR(right.max_m, 0.03, 1e-9);
  const auto left = tracking_error(trace, true, ref, 4.0, 10.0);
  EXPECT_NEAR(left.max_m, 0.05, 1e-9);
  EXPECT_GT(left.rms_m, 0.045);  // 0.05 but for the first half second (0 .. 0.05 m)
  EXPECT_LT(left.rms_m, 0.05);
  EXPECT_NEAR(left.samples, 501, 1);  // the ends fall on the boundaries, give or take rounding
}

TEST(DemoTraceTest, LocalisationErrorComparesEachPoseWithTheTruthAtItsStamp) {
  // The truth drives along x at 0.5 m/s and turns at 0.1 rad/s; the trace starts at wall 1000.
  Trace trace;
  for (int i = 0; i <= 100; ++i) {
    const double t = i * 0.02;
    trace.samples.push_back({t, {0.5 * t, 1.0, 0.1 * t}, {0.5 * t, 0.0, 0.0}, {}, {}, {}});
  }
  std::vector<duo::mission::PoseSample> poses;
  for (int i = 0; i < 30; ++i) {
    const double t = 0.013 + i * 0.05;  // between the trace's samples
    poses.push_back({1000.0 + t, 0.5 * t + (i == 7 ? 0.05 : 0.01), 1.0, 0.1 * t + 0.002});
  }
  poses.push_back({1000.0 + 9.0, 0.0, 0.0, 0.0});  // after the trace: not counted
  const auto e = localisation_error(trace, true, poses, 1000.0);
  EXPECT_EQ(e.samples, 30);
  EXPECT_NEAR(e.max_m, 0.05, 1e-9);
  EXPECT_NEAR(e.rms_m, std::sqrt((29 * 0.01 * 0.01 + 0.05 * 0.05) / 30), 1e-9);
  EXPECT_NEAR(e.heading_rms_rad, 0.002, 1e-9);
}

TEST(DemoTraceTest, ExecutedPlanSamplesTheTraceAtTheStepTime) {
  Trace trace;
  for (int i = 0; i <= 100; ++i)
    trace.samples.push_back({i * 0.02, {i * 0.01, 1.0, 0.0}, {i * 0.01, 0.0, 0.0}, {}, {}, {}});
  core::Plan planned;
  planned.step_time = 0.2;
  const auto p =
      executed_plan(trace, planned, 0.5, 1.0 + 1e-9);  // plan time 0 .. 1 s of [-0.5, 1.5]
  ASSERT_EQ(p.left.size(), 6u);
  EXPECT_NEAR(p.left.front().t, 0.0, 1e-9);
  EXPECT_NEAR(p.left.back().t, 1.0, 1e-9);
  EXPECT_NEAR(p.left[1].x, 0.35, 1e-9);  // trace t = 0.7 s
}

TEST(DemoTraceTest, DrivenAtPlanPointsInterpolatesEachPointsTimeAndStopsAtTheTracesEnd) {
  Trace trace;  // both robots at 0.5 m/s along x from trace time 0 to 2 s
  for (int i = 0; i <= 100; ++i)
    trace.samples.push_back({i * 0.02, {i * 0.01, 1.0, 0.0}, {i * 0.01, 0.0, 0.0}, {}, {}, {}});
  core::Plan sent;
  sent.net_length = 1.2;
  sent.left = line_x(0.0, 3.0, 1.0, 3.0, 11);  // points every 0.3 s of plan time
  sent.right = line_x(0.0, 3.0, 0.0, 3.0, 11);
  const auto p = driven_at_plan_points(trace, sent, 0.5);  // plan time 0 is trace time 0.5 s
  ASSERT_EQ(p.left.size(), 6u);                            // plan times 0 .. 1.5 s; 1.8 s is past
  EXPECT_EQ(p.right.size(), 6u);
  EXPECT_DOUBLE_EQ(p.net_length, 1.2);
  EXPECT_NEAR(p.left[0].x, 0.25, 1e-9);
  EXPECT_NEAR(p.left[1].t, 0.3, 1e-12);
  EXPECT_NEAR(p.left[1].x, 0.40, 1e-9);  // trace t = 0.8 s, between samples 40 and 41
  EXPECT_NEAR(p.right[5].x, 1.0, 1e-9);
  EXPECT_NEAR(p.right[5].y, 0.0, 1e-12);
}

TEST(DemoTraceTest, NetShapesAreTakenEveryPeriodOfPlanTimeAndAtTheEnd) {
  Trace trace;
  for (int i = 0; i <= 100; ++i) {  // trace t 0 .. 2 s; the net's first joint marks the sample
    TraceSample s;
    s.t = i * 0.02;
    s.net = {core::Vec2(i, 0), core::Vec2(i, 1)};
    trace.samples.push_back(s);
  }
  // Plan time = t - 0.5, over [0, 1.3]: samples 25 .. 90, every 0.5 s, then the last one.
  const auto nets = net_shapes(trace, 0.5, 1.3, 0.5);
  ASSERT_EQ(nets.size(), 4u);
  EXPECT_DOUBLE_EQ(nets[0][0].x(), 25);
  EXPECT_DOUBLE_EQ(nets[1][0].x(), 50);
  EXPECT_DOUBLE_EQ(nets[2][0].x(), 75);
  EXPECT_DOUBLE_EQ(nets[3][0].x(), 90);
  EXPECT_TRUE(net_shapes(trace, 5.0, 1.0, 0.5).empty());  // nothing in the window
}

TEST(DemoTraceTest, WheelTorquePlotIsWrittenInBothFormats) {
  Trace trace;
  for (int i = 0; i <= 50; ++i) {
    TraceSample s;
    s.t = i * 0.02;
    s.left_wheel_torque = {0.1 * i, -0.1 * i};
    s.right_wheel_torque = {0.05 * i, 0.0};
    trace.samples.push_back(s);
  }
  for (const char* name : {"duo-demo-torques.png", "duo-demo-torques.svg"}) {
    const fs::path out = fs::temp_directory_path() / name;
    plot_wheel_torques(trace, 0.0, 1.0, 1.5, "torques", out);
    EXPECT_GT(fs::file_size(out), 1000u) << name;
    fs::remove(out);
  }
  EXPECT_THROW(plot_wheel_torques(trace, 0.0, 1.0, 1.5, "torques", "/nonexistent/t.png"),
               core::PlotError);
}

class DemoTraceFileTest : public ::testing::Test {
 protected:
  void SetUp() override {
    file_ = fs::temp_directory_path() / ("duo-demo-trace-" + std::to_string(::getpid()) + ".jsonl");
  }
  void TearDown() override { fs::remove(file_); }
  void write(const std::string& text) { std::ofstream(file_) << text; }
  fs::path file_;
};

const char* kHeader =
    R"({"type":"header","format":"tetherduo-sim-trace/1","scenario":"x","step":0.001})";
std::string sample(double t, double x) {
  return R"({"t":)" + std::to_string(t) + R"(,"left":{"x":)" + std::to_string(x) +
         R"(,"y":1,"phi":0,"wheel_torque":[0.25,-0.5]},"right":{"x":0,"y":0,"phi":0.5,)"
         R"("wheel_torque":[0,1.25]},"objects":[[1.5,2.5,0,true]],"net":[[0.1,1],[0.05,0.5],[0,0]],)"
         R"("contacts":{}})";
}

TEST_F(DemoTraceFileTest, ReadsSamplesAndTheLastObjectsAndSkipsACutShortLastLine) {
  write(std::string(kHeader) + "\n" + sample(0.0, 0.1) + "\n" + sample(0.02, 0.2) +
        "\n{\"t\":0.04,\"le");
  const Trace t = read_trace(file_);
  ASSERT_EQ(t.samples.size(), 2u);
  EXPECT_DOUBLE_EQ(t.samples[1].t, 0.02);
  EXPECT_DOUBLE_EQ(t.samples[1].left.x, 0.2);
  EXPECT_DOUBLE_EQ(t.samples[1].right.phi, 0.5);
  ASSERT_EQ(t.final_objects.size(), 1u);
  EXPECT_DOUBLE_EQ(t.final_objects[0].y(), 2.5);
  EXPECT_DOUBLE_EQ(t.samples[1].left_wheel_torque[1], -0.5);
  EXPECT_DOUBLE_EQ(t.samples[1].right_wheel_torque[1], 1.25);
  ASSERT_EQ(t.samples[1].net.size(), 3u);
  EXPECT_DOUBLE_EQ(t.samples[1].net[1].x(), 0.05);
}

TEST_F(DemoTraceFileTest, RefusesABrokenLineInTheMiddleNamingItsNumber) {
  write(std::string(kHeader) + "\nnot json\n" + sample(0.0, 0.1) + "\n");
  try {
    read_trace(file_);
    FAIL() << "a broken line in the middle was accepted";
  } catch (const TraceError& e) {
    EXPECT_NE(std::string(e.what()).find(":2:"), std::string::npos) << e.what();
  }
}

TEST_F(DemoTraceFileTest, RefusesAMissingFieldAndAMissingOrEmptyFile) {
  write(std::string(kHeader) + "\n" + R"({"t":0,"left":{"x":0}})" + "\n");
  EXPECT_THROW(read_trace(file_), TraceError);
  write(std::string(kHeader) + "\n");
  EXPECT_THROW(read_trace(file_), TraceError);
  fs::remove(file_);
  EXPECT_THROW(read_trace(file_), TraceError);
}

}  // namespace
}  // namespace duo::cli::demo
