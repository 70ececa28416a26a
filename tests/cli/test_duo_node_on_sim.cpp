// `duo node list` and `duo node info` against the whole simulated duo, each program its own
// process (tests/support duo_on_sim.hpp): every program is listed under its node name, and a
// bridge's topics are those docs/middleware.md's table gives it.
#include <gtest/gtest.h>

#include <filesystem>
#include <string>
#include <vector>

#include "duo/test/duo_on_sim.hpp"
#include "duo/test/wait.hpp"

namespace duo::test {
namespace {

using namespace std::chrono_literals;

bool lists_all(const std::string& out, const std::vector<std::string>& nodes) {
  for (const auto& n : nodes) {
    if (out.find(n + "\n") == std::string::npos) return false;
  }
  return true;
}

TEST(DuoNodeOnSim, ListsEveryProgramOfTheDuoByName) {
  DuoOnSimOptions options;
  options.scenario = std::filesystem::path(DUO_SOURCE_DIR) / "scenarios" / "open-3.yaml";
  options.localizers = true;
  options.planner = true;
  DuoOnSim stack("duo-node-on-sim", options);
  const std::vector<std::string> nodes = {"/duo/sim",
                                          "/duo/planner",
                                          "/duo/left/bridge",
                                          "/duo/right/bridge",
                                          "/duo/left/controller",
                                          "/duo/right/controller",
                                          "/duo/left/localizer",
                                          "/duo/right/localizer"};
  // The programs come up at their own pace: list until all are there.
  RunResult listed;
  EXPECT_TRUE(wait_until(
      [&] {
        listed = stack.duo({"node", "list", "--wait", "1"});
        return listed.exit_code == 0 && lists_all(listed.out, nodes);
      },
      60s))
      << listed.out << listed.err << stack.err_of_all();
  // Our own tools' nodes are hidden, as ros2cli's are.
  EXPECT_EQ(listed.out.find("_duo"), std::string::npos) << listed.out;

  const auto info = stack.duo({"node", "info", "/duo/left/bridge"});
  ASSERT_EQ(info.exit_code, 0) << info.err;
  const auto subscribers = info.out.find("Subscribers:");
  const auto publishers = info.out.find("Publishers:");
  ASSERT_NE(subscribers, std::string::npos) << info.out;
  ASSERT_NE(publishers, std::string::npos) << info.out;
  EXPECT_NE(info.out.find("/duo/left/wheel_torque: duo_msgs/msg/WheelTorque", subscribers),
            std::string::npos)
      << info.out;
  EXPECT_NE(info.out.find("/duo/left/joint_states: sensor_msgs/msg/JointState", publishers),
            std::string::npos)
      << info.out;
}

}  // namespace
}  // namespace duo::test
