// A fresh /duo/plan writer: it joins the domain, waits until its latched writer has matched
// --readers readers, publishes one plan of --points points per robot, prints "published <id>"
// and stays until SIGINT/SIGTERM, or with --leave exits at once (a one-shot command). The peer
// of test_latched_plan.cpp.
#include <iostream>

#include "duo/common/app.hpp"
#include "duo/common/log.hpp"
#include "duo/services/node.hpp"

namespace {

duo_msgs::msg::DuoPlan make_plan(std::uint32_t id, int points) {
  duo_msgs::msg::DuoPlan plan;
  plan.plan_id(id);
  plan.scenario("latched-plan-probe");
  plan.left_robot("left");
  plan.right_robot("right");
  plan.step_time(0.1);
  for (int i = 0; i < points; ++i) {
    duo_msgs::msg::TrajectoryPoint p;
    p.t(0.1 * i);
    p.x(0.001 * i);
    p.y(1.0);
    plan.left().push_back(p);
    p.y(1.6);
    plan.right().push_back(p);
  }
  return plan;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"publish one latched plan from a fresh process, for tests", "services_plan_writer"};
  duo::app::CommonOptions common;
  duo::app::add_common_options(app, common);
  std::uint32_t plan_id = 1;
  int points = 200;
  std::size_t readers = 2;
  bool leave = false;
  app.add_option("--plan-id", plan_id, "the plan's id");
  app.add_option("--points", points, "points per robot")->check(CLI::NonNegativeNumber);
  app.add_option("--readers", readers, "readers to wait for before publishing");
  app.add_flag("--leave", leave, "exit as soon as the plan is written");
  return duo::app::run(app, argc, argv, common, [&] {
    duo::app::install_signal_handlers();
    const auto plan = make_plan(plan_id, points);
    duo::services::Node node("plan_writer", "/", duo::app::resolve_domain(common.domain));
    auto pub = node.create_publisher<duo_msgs::msg::DuoPlan>("/duo/plan",
                                                             duo::services::QosProfile::latched(1));
    while (!pub->wait_for_subscribers(readers, std::chrono::milliseconds(100))) {
      if (duo::app::shutdown_requested()) return duo::app::kExitFailed;
    }
    if (!pub->publish(plan)) return duo::app::kExitFailed;
    std::cout << "published " << plan_id << std::endl;
    if (leave) return duo::app::kExitOk;
    while (!duo::app::wait_for_shutdown(std::chrono::milliseconds(200))) {
    }
    return duo::app::kExitOk;
  });
}
