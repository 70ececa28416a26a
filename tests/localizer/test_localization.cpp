// The localiser's states with a scripted aligner in place of the scan matcher: what it does
// with good, poor and jumping matches, and when the pose is published.
#include <gtest/gtest.h>

#include <functional>
#include <memory>

#include "duo/localizer/localization.hpp"

namespace {

using duo::core::Pose2;
using duo::localizer::Localization;
using duo::localizer::LocalizationState;
using duo::localizer::LocalizerConfig;
using duo::localizer::OdometryHistory;
using duo::localizer::OtherRobot;
using duo::localizer::Revolution;
using duo::localizer::ScanAligner;
using duo::localizer::ScanMatch;
using duo::localizer::TimedPose;

//! Answers as the scene says: `truth` is where the robot is; a search finds it when it lies
//! within the window, a local match when within 0.25 m of the guess; `quality` is how well.
struct Scene {
  Pose2 truth{1.0, 2.0, 0.3};
  double quality{0.9};
  int searches{0};
  int aligns{0};
  std::optional<OtherRobot> last_other;
};

class ScriptedAligner : public ScanAligner {
 public:
  explicit ScriptedAligner(Scene& scene) : scene_(scene) {}
  ScanMatch align(const Revolution&, const OdometryHistory&, const Pose2& guess,
                  const std::optional<OtherRobot>& other) override {
    ++scene_.aligns;
    scene_.last_other = other;
    return answer(guess, 0.25);
  }
  ScanMatch search(const Revolution&, const OdometryHistory&, const Pose2& centre,
                   const std::optional<OtherRobot>& other) override {
    ++scene_.searches;
    scene_.last_other = other;
    return answer(centre, 0.3);
  }

 private:
  ScanMatch answer(const Pose2& from, double reach) const {
    ScanMatch m;
    const bool near = std::hypot(from.x - scene_.truth.x, from.y - scene_.truth.y) <= reach;
    m.pose = near ? scene_.truth : from;
    m.quality = near ? scene_.quality : 0.2;
    m.beams_used = 300;
    m.converged = true;
    m.covariance = Eigen::Vector3d(1e-6, 1e-6, 1e-6).asDiagonal();
    return m;
  }
  Scene& scene_;
};

//! A revolution of all-valid readings ending at `end`.
Revolution revolution_ending(double end, double range = 1.0) {
  Revolution r;
  for (auto& reading : r.readings) reading.range = range;
  r.start_time = end - r.period * 359.0 / 360.0;
  return r;
}

class LocalizationTest : public ::testing::Test {
 protected:
  LocalizationTest() : loc_(LocalizerConfig{}, std::make_unique<ScriptedAligner>(scene_)) {}

  //! Odometry standing still at the origin of its frame, 100 Hz up to `until`.
  void odometry_until(double until) {
    for (; t_ <= until + 1e-9; t_ += 0.01) loc_.add_odometry({t_, odom_});
  }
  //! One revolution ending now, after the odometry up to it.
  duo::localizer::ScanOutcome scan() {
    odometry_until(next_scan_);
    const auto out = loc_.process(revolution_ending(next_scan_));
    next_scan_ += 0.2;
    return out;
  }
  LocalizationState state() const { return loc_.status().state; }

  Scene scene_;
  Localization loc_;
  Pose2 odom_{};
  double t_{100.0};
  double next_scan_{100.5};
};

TEST_F(LocalizationTest, WaitsForAStartThenSearchesAndTracks) {
  auto out = scan();
  EXPECT_EQ(state(), LocalizationState::kWaiting);
  EXPECT_NE(loc_.status().reason.find("start pose"), std::string::npos) << loc_.status().reason;
  EXPECT_FALSE(loc_.pose_for({t_, odom_}).has_value());

  loc_.set_start({1.2, 2.1, 0.0});  // 0.22 m and 17 degrees off: the search finds it
  out = scan();
  EXPECT_EQ(state(), LocalizationState::kTracking);
  EXPECT_TRUE(out.state_changed);
  EXPECT_NE(out.message.find("localised"), std::string::npos) << out.message;
  EXPECT_EQ(scene_.searches, 1);
  const auto pose = loc_.pose_for({t_, odom_});
  ASSERT_TRUE(pose.has_value());
  EXPECT_NEAR(pose->pose.x, 1.0, 1e-9);
  EXPECT_NEAR(pose->pose.y, 2.0, 1e-9);
  // From now on each revolution is a local match from the prediction.
  scan();
  EXPECT_EQ(scene_.aligns, 1);
  EXPECT_EQ(scene_.searches, 1);
}

TEST_F(LocalizationTest, AStartTooFarAwayKeepsItInitialising) {
  loc_.set_start({2.0, 2.0, 0.3});  // 1 m off
  scan();
  EXPECT_EQ(state(), LocalizationState::kInitializing);
  EXPECT_NE(loc_.status().reason.find("no match around the start"), std::string::npos);
  EXPECT_FALSE(loc_.pose_for({t_, odom_}).has_value());
}

TEST_F(LocalizationTest, PoorMatchesForASecondMakeItLostAndStopThePose) {
  loc_.set_start(scene_.truth);
  scan();
  ASSERT_EQ(state(), LocalizationState::kTracking);
  scene_.quality = 0.3;                // someone stands in front of the scanner
  for (int k = 0; k < 4; ++k) scan();  // 0.8 s
  EXPECT_EQ(state(), LocalizationState::kTracking);
  EXPECT_TRUE(loc_.pose_for({t_, odom_}).has_value());
  auto out = scan();  // 1.0 s
  EXPECT_EQ(state(), LocalizationState::kLost);
  EXPECT_NE(out.message.find("lost"), std::string::npos) << out.message;
  EXPECT_FALSE(loc_.pose_for({t_, odom_}).has_value());
  EXPECT_GE(loc_.status().scans_rejected, 5u);

  // The view comes back: three agreeing matches and it resumes.
  scene_.quality = 0.9;
  scan();
  scan();
  EXPECT_EQ(state(), LocalizationState::kLost);
  out = scan();
  EXPECT_EQ(state(), LocalizationState::kTracking);
  EXPECT_NE(out.message.find("relocalised"), std::string::npos) << out.message;
  EXPECT_EQ(loc_.status().relocalisations, 1u);
}

TEST_F(LocalizationTest, AGoodMatchTheOdometryCannotExplainIsLostAtOnce) {
  loc_.set_start(scene_.truth);
  scan();
  ASSERT_EQ(state(), LocalizationState::kTracking);
  scene_.truth.x += 0.17;  // pushed 22 cm, the wheels not turning: within the matcher's reach
  scene_.truth.y += 0.14;
  const auto out = scan();
  EXPECT_EQ(state(), LocalizationState::kLost);
  EXPECT_NE(out.message.find("odometry"), std::string::npos) << out.message;
  EXPECT_FALSE(loc_.pose_for({t_, odom_}).has_value());
  scan();
  scan();  // the jump's match and two that agree with it
  EXPECT_EQ(state(), LocalizationState::kTracking);
  EXPECT_NEAR(loc_.pose_for({t_, odom_})->pose.x, scene_.truth.x, 1e-9);
}

TEST_F(LocalizationTest, AKidnappedRobotStaysLostUntilItIsBack) {
  loc_.set_start(scene_.truth);
  scan();
  const Pose2 home = scene_.truth;
  scene_.truth.x += 1.0;  // carried a metre away: out of every match's reach
  for (int k = 0; k < 5; ++k) scan();
  EXPECT_EQ(state(), LocalizationState::kLost);
  for (int k = 0; k < 10; ++k) scan();
  EXPECT_EQ(state(), LocalizationState::kLost);
  EXPECT_FALSE(loc_.pose_for({t_, odom_}).has_value());
  scene_.truth = home;  // carried back
  for (int k = 0; k < 3; ++k) scan();
  EXPECT_EQ(state(), LocalizationState::kTracking);
}

TEST_F(LocalizationTest, ARevolutionWithTooFewReadingsOrNoOdometryIsRejected) {
  loc_.set_start(scene_.truth);
  // No odometry at all yet.
  EXPECT_EQ(loc_.process(revolution_ending(50.0)).state, LocalizationState::kWaiting);
  EXPECT_NE(loc_.status().reason.find("odometry"), std::string::npos);
  scan();
  ASSERT_EQ(state(), LocalizationState::kTracking);
  odometry_until(next_scan_);
  const auto rejected_before = loc_.status().scans_rejected;
  loc_.process(revolution_ending(next_scan_, 0.0));  // the scanner sees nothing
  EXPECT_EQ(loc_.status().scans_rejected, rejected_before + 1);
  EXPECT_EQ(state(), LocalizationState::kTracking);  // one revolution is not a second
}

TEST_F(LocalizationTest, ASilentScannerStopsThePoseAndIsLost) {
  loc_.set_start(scene_.truth);
  scan();
  ASSERT_EQ(state(), LocalizationState::kTracking);
  const double last_end = next_scan_ - 0.2;
  odometry_until(last_end + 0.9);  // the wheels go on, no revolution comes
  EXPECT_TRUE(loc_.pose_for({last_end + 0.9, odom_}).has_value());
  EXPECT_EQ(loc_.check_silence(last_end + 0.9).state, LocalizationState::kTracking);
  odometry_until(last_end + 1.2);
  EXPECT_FALSE(loc_.pose_for({last_end + 1.2, odom_}).has_value());
  const auto out = loc_.check_silence(last_end + 1.2);
  EXPECT_EQ(out.state, LocalizationState::kLost);
  EXPECT_NE(out.message.find("scanner"), std::string::npos) << out.message;
  EXPECT_NE(loc_.status().reason.find("no revolution"), std::string::npos);
}

TEST_F(LocalizationTest, PoorMatchesAreLostForTheirQualityNotForSilence) {
  loc_.set_start(scene_.truth);
  scan();
  ASSERT_EQ(state(), LocalizationState::kTracking);
  scene_.quality = 0.3;
  for (int k = 0; k < 4; ++k) scan();  // revolutions keep coming, none fused: 0.8 s
  // Between two revolutions, past a second since the last fused one: not silence.
  EXPECT_EQ(loc_.check_silence(next_scan_ + 0.05).state, LocalizationState::kTracking);
  scan();  // 1.0 s of poor matches
  EXPECT_EQ(state(), LocalizationState::kLost);
  EXPECT_NE(loc_.status().reason.find("quality"), std::string::npos) << loc_.status().reason;
}

TEST_F(LocalizationTest, TheOtherRobotIsPassedOnWhileFresh) {
  loc_.set_start(scene_.truth);
  loc_.set_other_robot({next_scan_, {3.0, 2.0, 0.0}});
  scan();
  ASSERT_TRUE(scene_.last_other.has_value());
  EXPECT_NEAR(scene_.last_other->position.x(), 3.0, 1e-12);
  for (int k = 0; k < 3; ++k) scan();  // 0.6 s later, with no newer pose of it
  EXPECT_FALSE(scene_.last_other.has_value());
}

}  // namespace
