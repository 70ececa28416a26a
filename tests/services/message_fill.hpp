#pragma once
// Fills every message type with distinct non-default values, so a round trip that drops or
// swaps a field is caught. One overload per type; a type without one fails to compile in the
// round-trip test, which covers duo::msgs::AllTypes.

#include <cstdint>
#include <random>
#include <string>

#include "duo/msgs/all.hpp"

namespace duo::test {

class Filler {
 public:
  explicit Filler(unsigned seed) : rng_(seed) {}

  double d() { return std::uniform_real_distribution<double>(-1e3, 1e3)(rng_); }
  float f() { return static_cast<float>(d()); }
  std::uint32_t u() { return static_cast<std::uint32_t>(rng_() % 1000000u + 1u); }
  std::uint64_t u64() { return (static_cast<std::uint64_t>(rng_()) << 32) | rng_(); }
  std::int32_t i() { return static_cast<std::int32_t>(rng_() % 2000000u) - 1000000; }
  std::uint8_t u8() { return static_cast<std::uint8_t>(rng_() % 250u + 1u); }
  std::int8_t i8() { return static_cast<std::int8_t>(static_cast<int>(rng_() % 200u) - 100); }
  bool b() { return (rng_() & 1u) != 0; }
  std::string s() { return "s" + std::to_string(rng_()) + "/é"; }

  void fill(builtin_interfaces::msg::Time& m) {
    m.sec(i());
    m.nanosec(u());
  }
  void fill(builtin_interfaces::msg::Duration& m) {
    m.sec(i());
    m.nanosec(u());
  }
  void fill(std_msgs::msg::Header& m) {
    fill(m.stamp());
    m.frame_id(s());
  }
  void fill(geometry_msgs::msg::Point& m) {
    m.x(d());
    m.y(d());
    m.z(d());
  }
  void fill(geometry_msgs::msg::Vector3& m) {
    m.x(d());
    m.y(d());
    m.z(d());
  }
  void fill(geometry_msgs::msg::Quaternion& m) {
    m.x(d());
    m.y(d());
    m.z(d());
    m.w(d());
  }
  void fill(geometry_msgs::msg::Pose& m) {
    fill(m.position());
    fill(m.orientation());
  }
  void fill(geometry_msgs::msg::PoseStamped& m) {
    fill(m.header());
    fill(m.pose());
  }
  void fill(geometry_msgs::msg::PoseWithCovariance& m) {
    fill(m.pose());
    for (auto& c : m.covariance()) c = d();
  }
  void fill(geometry_msgs::msg::PoseWithCovarianceStamped& m) {
    fill(m.header());
    fill(m.pose());
  }
  void fill(sensor_msgs::msg::LaserScan& m) {
    fill(m.header());
    m.angle_min(f());
    m.angle_max(f());
    m.angle_increment(f());
    m.time_increment(f());
    m.scan_time(f());
    m.range_min(f());
    m.range_max(f());
    m.ranges().resize(360);
    for (auto& r : m.ranges()) r = f();
    m.intensities() = {f(), f(), f()};
  }
  void fill(duo_msgs::msg::LocalizerStatus& m) {
    fill(m.stamp());
    m.robot(s());
    m.state(s());
    m.reason(s());
    m.port(s());
    m.match_quality(d());
    m.beams_used(u());
    m.scans(u64());
    m.scans_rejected(u64());
    m.relocalisations(u64());
    m.decode_errors(u64());
    m.reconnects(u64());
    m.scan_rate_hz(d());
    m.latency_ms(d());
  }
  void fill(geometry_msgs::msg::Twist& m) {
    fill(m.linear());
    fill(m.angular());
  }
  void fill(geometry_msgs::msg::TwistWithCovariance& m) {
    fill(m.twist());
    for (auto& c : m.covariance()) c = d();
  }
  void fill(nav_msgs::msg::Odometry& m) {
    fill(m.header());
    m.child_frame_id(s());
    fill(m.pose());
    fill(m.twist());
  }
  void fill(nav_msgs::msg::Path& m) {
    fill(m.header());
    m.poses().resize(3);
    for (auto& p : m.poses()) fill(p);
  }
  void fill(nav_msgs::msg::MapMetaData& m) {
    fill(m.map_load_time());
    m.resolution(f());
    m.width(u());
    m.height(u());
    fill(m.origin());
  }
  void fill(nav_msgs::msg::OccupancyGrid& m) {
    fill(m.header());
    fill(m.info());
    m.data().resize(257);
    for (auto& c : m.data()) c = i8();
  }
  void fill(sensor_msgs::msg::JointState& m) {
    fill(m.header());
    m.name() = {s(), s()};
    m.position() = {d(), d()};
    m.velocity() = {d(), d()};
    m.effort() = {d(), d()};
  }
  void fill(duo_msgs::msg::WheelTorque& m) {
    fill(m.stamp());
    m.left(d());
    m.right(d());
    m.seq(u());
    fill(m.pose_stamp());
  }
  void fill(duo_msgs::msg::LoopStats& m) {
    m.rate_hz(d());
    m.period_mean(d());
    m.period_p50(d());
    m.period_p99(d());
    m.period_max(d());
    m.cycles(u64());
    m.overruns(u64());
  }
  void fill(duo_msgs::msg::ControllerStatus& m) {
    fill(m.stamp());
    m.robot(s());
    m.state(s());
    m.reason(s());
    m.controller(s());
    m.plan_id(u());
    m.plan_time(d());
    m.tracking_error(d());
    m.tracking_error_rms(d());
    m.tracking_error_max(d());
    m.heading_error(d());
    m.torque_left(d());
    m.torque_right(d());
    m.saturated(true);
    fill(m.loop());
    m.delta_x() = {d(), d(), d(), d()};
    m.delta_m() = {d(), d(), d(), d()};
    m.payload_mass_estimate(d());
    m.drag_force_estimate(d());
  }
  void fill(duo_msgs::msg::ServoStatus& m) {
    m.id(u8());
    m.joint(s());
    m.temperature_c(d());
    m.voltage_v(d());
    m.current_a(d());
    m.hardware_error(u8());
    m.alert(true);
  }
  void fill(duo_msgs::msg::BridgeStatus& m) {
    fill(m.stamp());
    m.robot(s());
    m.state(s());
    m.reason(s());
    m.port(s());
    fill(m.cycle());
    m.bus_errors(u64());
    m.retries(u64());
    m.watchdog_trips(u64());
    m.reconnects(u64());
    m.stop_engaged(true);
    m.fast_sync_read(true);
    m.bytes_per_cycle(u());
    m.servos().resize(2);
    for (auto& sv : m.servos()) fill(sv);
  }
  void fill(duo_msgs::msg::TrajectoryPoint& m) {
    m.t(d());
    m.x(d());
    m.y(d());
    m.phi(d());
  }
  void fill(duo_msgs::msg::DuoPlan& m) {
    fill(m.header());
    m.plan_id(u());
    m.scenario(s());
    m.left_robot(s());
    m.right_robot(s());
    fill(m.start_time());
    m.step_time(d());
    m.net_length(d());
    m.d_min(d());
    m.d_rest(d());
    m.left().resize(5);
    m.right().resize(5);
    for (auto& p : m.left()) fill(p);
    for (auto& p : m.right()) fill(p);
  }
  void fill(duo_msgs::msg::MissionState& m) {
    fill(m.stamp());
    m.scenario(s());
    m.state(s());
    m.message(s());
    m.plan_id(u());
    m.elapsed(d());
    m.progress(d());
    m.objects_total(u());
    m.objects_in_net(u());
  }
  void fill(duo_msgs::msg::Stop& m) {
    fill(m.stamp());
    m.who(s());
    m.why(s());
    m.engage(true);
  }
  void fill(duo_msgs::msg::ObjectState& m) {
    m.id(u());
    m.x(d());
    m.y(d());
    m.in_net(true);
  }
  void fill(duo_msgs::msg::ObjectStates& m) {
    fill(m.stamp());
    m.objects().resize(13);
    for (auto& o : m.objects()) fill(o);
  }
  void fill(duo_msgs::msg::PlanProgress& m) {
    m.request_id(s());
    m.stage(s());
    m.iteration(u());
    m.cost(d());
    m.elapsed(d());
    m.message(s());
  }
  void fill(duo_msgs::msg::PlanCancel& m) { m.request_id(s()); }
  void fill(duo_msgs::msg::PlannerStatus& m) {
    fill(m.stamp());
    m.workers(u());
    m.running(u());
    m.queued(u());
    m.queue_limit(u());
    m.accepted(u64());
    m.refused(u64());
    m.finished(u64());
    m.last_request_id(s());
    m.last_outcome(s());
    m.last_seconds(d());
  }
  void fill(duo_msgs::msg::Box& m) {
    m.center_x(d());
    m.center_y(d());
    m.width(d());
    m.height(d());
  }
  void fill(duo_msgs::msg::ObjectSpec& m) {
    m.x(d());
    m.y(d());
    m.size(d());
    m.mass(d());
  }
  void fill(duo_msgs::msg::Pose2D& m) {
    m.x(d());
    m.y(d());
    m.phi(d());
  }
  void fill(duo_msgs::srv::PlanTask_Request& m) {
    m.request_id(s());
    m.name(s());
    fill(m.grid());
    m.grid_resolution(d());
    m.obstacles().resize(2);
    for (auto& o : m.obstacles()) fill(o);
    m.objects().resize(3);
    for (auto& o : m.objects()) fill(o);
    fill(m.start_left());
    fill(m.start_right());
    fill(m.goal_left());
    fill(m.goal_right());
    m.robot_radius(d());
    m.net_auto(true);
    m.net_length(d());
    m.net_search_min(d());
    m.net_search_max(d());
    m.n_points(i());
    m.safety_margin(d());
    m.step_length_max(d());
    m.step_turn_max(d());
    m.step_time(d());
    m.iterations(i());
    m.expansion(s());
    m.weights().resize(14);
    for (auto& w : m.weights()) w = d();
    m.max_time(d());
  }
  void fill(duo_msgs::srv::SimReset_Request& m) { m.who(s()); }
  void fill(duo_msgs::srv::SimReset_Response& m) {
    m.ok(b());
    m.message(s());
  }
  void fill(duo_msgs::srv::ClockSync_Request& m) {
    fill(m.client_send());
    m.client(s());
  }
  void fill(duo_msgs::srv::ClockSync_Response& m) {
    fill(m.client_send());
    fill(m.server_receive());
    fill(m.server_send());
    m.server(s());
  }
  void fill(duo_msgs::srv::PlanTask_Response& m) {
    m.request_id(s());
    m.status(s());
    m.message(s());
    m.error_code(s());
    m.plan_json(s());
  }

  void fill(rmw_dds_common::msg::Gid& m) {
    for (auto& b : m.data()) b = u8();
  }
  void fill(rmw_dds_common::msg::NodeEntitiesInfo& m) {
    m.node_namespace(s());
    m.node_name(s());
    m.reader_gid_seq().resize(3);
    for (auto& g : m.reader_gid_seq()) fill(g);
    m.writer_gid_seq().resize(2);
    for (auto& g : m.writer_gid_seq()) fill(g);
  }
  void fill(rmw_dds_common::msg::ParticipantEntitiesInfo& m) {
    fill(m.gid());
    m.node_entities_info_seq().resize(2);
    for (auto& n : m.node_entities_info_seq()) fill(n);
  }

 private:
  std::mt19937 rng_;
};

}  // namespace duo::test
