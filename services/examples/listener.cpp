// duo-example-listener: receives WheelTorque samples and exits 0 after --count of them
// (1 when --timeout passes first). Prints one line per sample on stdout.
#include <atomic>
#include <iostream>

#include "duo/common/app.hpp"
#include "duo/common/config/rule.hpp"
#include "duo/common/log.hpp"
#include "duo/services/node.hpp"

int main(int argc, char** argv) {
  CLI::App app{"Listen on /duo/example/wheel_torque", "duo-example-listener"};
  duo::app::CommonOptions common;
  duo::app::add_common_options(app, common);
  int count = 100;
  double timeout = 30.0;
  app.add_option("--count", count, "samples to wait for")->check(CLI::PositiveNumber);
  app.add_option("--timeout", timeout, "seconds to wait in all")->check(CLI::PositiveNumber);
  return duo::app::run(app, argc, argv, common, [&] {
    if (duo::app::print_config(app, common,
                               "listener:\n  count: " + std::to_string(count) +
                                   "  # samples to wait for\n  timeout: " +
                                   duo::config::format_number(timeout) + "  # seconds in all\n")) {
      return duo::app::kExitOk;
    }
    duo::app::install_signal_handlers();
    auto log = duo::log::get("listener");
    duo::services::Node node("listener", "/duo/example", duo::app::resolve_domain(common.domain));
    std::atomic<int> received{0};
    auto sub = node.create_subscription<duo_msgs::msg::WheelTorque>(
        "wheel_torque", duo::services::QosProfile::latched(1000),
        [&](const duo_msgs::msg::WheelTorque& m) {
          std::cout << "seq " << m.seq() << " left " << m.left() << " right " << m.right()
                    << std::endl;
          ++received;
        });
    const auto deadline = std::chrono::steady_clock::now() +
                          std::chrono::milliseconds(static_cast<long>(timeout * 1000));
    while (received.load() < count && std::chrono::steady_clock::now() < deadline) {
      if (duo::app::wait_for_shutdown(std::chrono::milliseconds(10))) break;
    }
    if (received.load() < count) {
      log->error("received {} of {} samples", received.load(), count);
      return duo::app::kExitFailed;
    }
    log->info("received {} samples", received.load());
    return 0;
  });
}
