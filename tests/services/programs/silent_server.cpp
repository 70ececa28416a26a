// A /duo/plan server that reads requests and never answers: the peer of the test that
// kills a server in the middle of a call. Prints "request <id>" per request on stdout.
#include <iostream>

#include "duo/common/app.hpp"
#include "duo/services/node.hpp"

int main(int argc, char** argv) {
  CLI::App app{"silent /duo/plan server for tests", "services_silent_server"};
  duo::app::CommonOptions common;
  duo::app::add_common_options(app, common);
  return duo::app::run(app, argc, argv, common, [&] {
    duo::app::install_signal_handlers();
    duo::services::Node node("silent_planner", "/", duo::app::resolve_domain(common.domain));
    auto server =
        node.create_service<duo_msgs::srv::PlanTask_Request, duo_msgs::srv::PlanTask_Response>(
            "/duo/plan",
            [](const duo::services::RequestHandle&, const duo_msgs::srv::PlanTask_Request& r) {
              std::cout << "request " << r.request_id() << std::endl;
            });
    while (!duo::app::wait_for_shutdown(std::chrono::seconds(1))) {
    }
    return 0;
  });
}
