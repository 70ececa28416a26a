#pragma once
// The localiser's settings (the `localizer:` section of its --config file, docs/localization.md):
// when a scan is good, when the robot counts as lost, how it comes back, and the filter's.

#include <string>

#include "duo/common/config/fields.hpp"
#include "duo/localizer/matcher_config.hpp"
#include "duo/localizer/pose_filter.hpp"

namespace duo::localizer {

struct TrackingConfig {
  // Quality of right poses: 1.0 clean, above 0.75 among unmapped clutter; wrong ones reach 0.64
  // (docs/localization.md, "Scan matching").
  double min_quality{0.7};           // a match below this is rejected
  double start_quality{0.7};         // the start's coarse search must reach this
  double max_behind_walls{0.02};     // a match with more readings through walls is rejected
  double lost_after{1.0};            // [s] of rejected matches: lost
  double max_jump{0.2};              // [m] a good match this far from the prediction: lost
  double max_heading_jump{0.35};     // [rad] likewise
  int relocalise_scans{3};           // consecutive good, odometry-consistent matches to resume
  double consistent_position{0.05};  // [m] between two relocalisation candidates
  double consistent_heading{0.05};   // [rad]
  int min_beams{60};                 // fewer valid readings: the revolution is rejected
  double other_robot_timeout{0.5};   // [s] an older pose of the other robot is not used

  template <typename Archive>
  void describe(Archive& a) {
    using config::Rule;
    a.field("min_quality", min_quality, "", Rule::in(0, 1),
            "a scan match of lower quality (fraction of readings on the map) is rejected");
    a.field("start_quality", start_quality, "", Rule::in(0, 1),
            "the coarse search at the start must reach this quality");
    a.field("max_behind_walls", max_behind_walls, "", Rule::in(0, 1),
            "a match with a larger fraction of readings ending inside obstacles is rejected");
    a.field("lost_after", lost_after, "s", Rule::above_up_to(0, 10),
            "rejected scan matches for this long: lost (the pose stops)");
    a.field("max_jump", max_jump, "m", Rule::above_up_to(0, 5),
            "a good match this far from where the odometry puts the robot: lost");
    a.field("max_heading_jump", max_heading_jump, "rad", Rule::above_up_to(0, 3.2),
            "a good match this far in heading from the odometry's: lost");
    a.field("relocalise_scans", relocalise_scans, "", Rule::in(1, 50),
            "consecutive good matches that agree with the odometry before the pose resumes");
    a.field("consistent_position", consistent_position, "m", Rule::above_up_to(0, 1),
            "two relocalisation matches agree when this close, after the odometry's motion");
    a.field("consistent_heading", consistent_heading, "rad", Rule::above_up_to(0, 1),
            "two relocalisation matches agree when this close in heading");
    a.field("min_beams", min_beams, "", Rule::in(3, 360),
            "a revolution with fewer usable readings is rejected");
    a.field("other_robot_timeout", other_robot_timeout, "s", Rule::above_up_to(0, 10),
            "the other robot's pose is used while younger than this");
    a.check(start_quality >= min_quality, "start_quality", "must be at least min_quality");
  }
};

struct LocalizerConfig {
  std::string robot{"left"};         // --robot: topics under /duo/<robot>
  std::string port{"/dev/ttyUSB0"};  // the LDS-01's USB serial adapter (CP2102)
  TrackingConfig tracking;
  MatcherConfig matcher;
  FilterConfig filter;
  double publish_rate{100};  // [Hz] of /duo/<robot>/pose: at most every odometry sample
  double status_rate{2};     // [Hz] of the status topic (and on every change of state)

  template <typename Archive>
  void describe(Archive& a) {
    using config::Rule;
    a.field("robot", robot, "", Rule::one_of({"left", "right"}), "which robot (--robot)");
    a.field("port", port, "", Rule::non_empty(), "the LDS-01's serial device (--port)");
    a.section("tracking", tracking, "when a match is good, when the robot is lost");
    a.section("matcher", matcher, "scan matching on the map's distance field");
    a.section("filter", filter, "the fusion of scan matches with wheel odometry");
    a.field("publish_rate", publish_rate, "Hz", Rule::in(30, 500),
            "the pose's rate; it is published on odometry samples, so at most theirs (100 Hz)");
    a.field("status_rate", status_rate, "Hz", Rule::in(0.1, 50), "the status topic's rate");
  }
};

}  // namespace duo::localizer
