// duo-example-talker: publishes WheelTorque samples at a fixed rate. With duo-example-listener
// it checks that two machines (or processes) on one domain talk to each other.
#include "duo/common/app.hpp"
#include "duo/common/config/rule.hpp"
#include "duo/common/log.hpp"
#include "duo/common/rate_loop.hpp"
#include "duo/services/node.hpp"
#include "duo/services/time.hpp"

int main(int argc, char** argv) {
  CLI::App app{"Publish duo_msgs/WheelTorque on /duo/example/wheel_torque", "duo-example-talker"};
  duo::app::CommonOptions common;
  duo::app::add_common_options(app, common);
  int count = 100;
  double rate = 100.0;
  app.add_option("--count", count, "samples to send (0: until stopped)")
      ->check(CLI::NonNegativeNumber);
  app.add_option("--rate", rate, "samples per second")->check(CLI::PositiveNumber);
  return duo::app::run(app, argc, argv, common, [&] {
    if (duo::app::print_config(app, common,
                               "talker:\n  count: " + std::to_string(count) +
                                   "  # samples to send (0: until stopped)\n  rate: " +
                                   duo::config::format_number(rate) + "  # samples per second\n")) {
      return duo::app::kExitOk;
    }
    duo::app::install_signal_handlers();
    auto log = duo::log::get("talker");
    duo::services::Node node("talker", "/duo/example", duo::app::resolve_domain(common.domain));
    // Transient local: a listener whose reader matches a moment after the talker's writer
    // still gets the first samples.
    auto pub = node.create_publisher<duo_msgs::msg::WheelTorque>(
        "wheel_torque", duo::services::QosProfile::latched(1000));
    duo::app::notify_ready();
    log->info("waiting for a listener on {}", pub->topic());
    while (!pub->wait_for_subscribers(1, std::chrono::milliseconds(200))) {
      if (duo::app::shutdown_requested()) {
        duo::app::notify_stopping();
        return 0;
      }
    }
    duo::common::RateLoop loop(std::chrono::nanoseconds(static_cast<long>(1e9 / rate)));
    std::uint32_t seq = 0;
    loop.run([&](auto) {
      duo_msgs::msg::WheelTorque m;
      m.stamp(duo::services::now_stamp());
      m.seq(seq);
      m.left(0.01 * seq);
      m.right(-0.01 * seq);
      pub->publish(m);
      ++seq;
      return !duo::app::shutdown_requested() && (count == 0 || seq < static_cast<unsigned>(count));
    });
    log->info("sent {} samples", seq);
    duo::app::notify_stopping();
    // Stay until the listener has what it needs (or we are told to go).
    while (pub->subscriber_count() > 0 &&
           !duo::app::wait_for_shutdown(std::chrono::milliseconds(50))) {
    }
    return 0;
  });
}
