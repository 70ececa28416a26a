// A /duo/plan reader that prints "plan <id> <left points> <right points>" per sample on stdout
// until SIGINT/SIGTERM: a stand-in for a controller agent in test_latched_plan.cpp. With --stuck
// it prints "stuck in plan <id>" and never returns from its first sample's callback: a process
// killed in the middle of a message (test_restart_after_kill.cpp).
#include <iostream>
#include <thread>

#include "duo/common/app.hpp"
#include "duo/services/node.hpp"

int main(int argc, char** argv) {
  CLI::App app{"print every plan received on /duo/plan, for tests", "services_plan_reader"};
  duo::app::CommonOptions common;
  duo::app::add_common_options(app, common);
  std::string name = "plan_reader";
  app.add_option("--name", name, "the node's name");
  bool stuck = false;
  app.add_flag("--stuck", stuck, "block in the first sample's callback until killed");
  return duo::app::run(app, argc, argv, common, [&] {
    duo::app::install_signal_handlers();
    duo::services::Node node(name, "/", duo::app::resolve_domain(common.domain));
    auto sub = node.create_subscription<duo_msgs::msg::DuoPlan>(
        "/duo/plan", duo::services::QosProfile::latched(1), [&](const duo_msgs::msg::DuoPlan& m) {
          if (stuck) {
            std::cout << "stuck in plan " << m.plan_id() << std::endl;
            for (;;) std::this_thread::sleep_for(std::chrono::hours(1));
          }
          std::cout << "plan " << m.plan_id() << " " << m.left().size() << " " << m.right().size()
                    << std::endl;
        });
    std::cout << "ready" << std::endl;
    while (!duo::app::wait_for_shutdown(std::chrono::milliseconds(200))) {
    }
    return duo::app::kExitOk;
  });
}
