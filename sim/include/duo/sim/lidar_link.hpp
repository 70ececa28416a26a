#pragma once
// One robot's LDS-01 as an emulated scanner on a pseudo-terminal (tetherduo::lds_emulation):
// on every physics step it takes the readings whose instants have come (reading i of
// revolution n at n T + i T / 360, T = 60 / rpm), each ray-cast from the scanner's pose at
// that step, against the map and the other robot, with range noise and dropouts, and pushes
// them into the scanner, which sends packet k once its six readings are in. What duo-localizer
// opens as it would open the real scanner's /dev/ttyUSB0.
//
// The angle convention is the driver's (revolution.hpp): reading i points i degrees clockwise
// from the scanner's forward axis, i.e. at -i degrees in the scanner frame.

#include <cstdint>
#include <filesystem>
#include <memory>
#include <random>
#include <string>

#include "duo/common/robot_description.hpp"
#include "duo/core/geometry.hpp"
#include "duo/core/grid.hpp"
#include "duo/lds_emulation/emulated_lds01.hpp"
#include "duo/sim/params.hpp"
#include "duo/sim/world.hpp"

namespace duo::sim {

struct LidarLinkOptions {
  LidarParams params;
  MountPose mount;  // the scanner in base_footprint (the robot description's `scanner`)
  //! The other robot as the beam sees it: a cylinder of this radius (the description's
  //! `radius`) about the centre of its footprint, `other_centre` ahead of its axle midpoint.
  double other_radius{0.21};
  double other_centre{-0.064};
  std::filesystem::path link;  // a symlink to the pty (e.g. <pty-dir>/left-lidar); empty: none

  static LidarLinkOptions of(const LidarParams& params, const RobotDescription& robot,
                             std::filesystem::path link = {}) {
    return {params, robot.scanner, robot.radius, (robot.footprint_back + robot.footprint_front) / 2,
            std::move(link)};
  }
};

class LidarLink {
 public:
  //! Opens the pty; throws std::runtime_error (openpty, the symlink), config::ConfigError for
  //! params out of their rules.
  LidarLink(Side side, core::OccupancyGrid map, const LidarLinkOptions& options);

  Side side() const { return side_; }
  //! What `duo-localizer --port` opens: the symlink when there is one, else /dev/pts/N.
  std::string port() const { return scanner_->port(); }
  std::string device() const { return scanner_->slave_path(); }

  //! After a physics step at simulated time `time` [s]: every reading due by then, measured at
  //! these poses (the axle midpoints). While the scanner does not stream, nothing is cast:
  //! no-returns are pushed so the revolution keeps its count.
  void step(double time, const core::Pose2& self, const core::Pose2& other);

  //! The noise-free range [m] of reading i at these poses: the nearer of the map and the other
  //! robot, 0 when neither is within the sensor's range (kMinRange .. kMaxRange).
  double true_range(int i, const core::Pose2& self, const core::Pose2& other) const;
  //! Reading i as the scanner reports it: true_range plus noise, a dropout now and then, 0
  //! outside kMinRange .. kMaxRange. Draws from the link's seeded generator.
  localizer::Reading measure(int i, const core::Pose2& self, const core::Pose2& other);

  //! The scanner's pose in the map for the robot at `self`.
  core::Pose2 scanner_pose(const core::Pose2& self) const;
  //! Simulated time [s] of the next reading to be taken, and its index.
  double next_time() const;
  int next_index() const { return static_cast<int>(taken_ % localizer::kReadingsPerRevolution); }
  double period() const { return 60.0 / options_.params.rpm; }

  localizer::EmulatedLds01& scanner() { return *scanner_; }

  static constexpr std::uint16_t kIntensity = 1000;  // of every return (the sim has no albedo)

 private:
  double cast(const core::Pose2& scanner, double angle, const core::Pose2& other,
              double max_range) const;

  Side side_;
  core::OccupancyGrid map_;
  LidarLinkOptions options_;
  std::uint64_t taken_{0};  // readings taken since the start: the next one's instant
  std::mt19937_64 rng_;
  std::normal_distribution<double> noise_;
  std::uniform_real_distribution<double> uniform_{0.0, 1.0};
  std::unique_ptr<localizer::EmulatedLds01> scanner_;
};

}  // namespace duo::sim
