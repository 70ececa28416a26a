// What docs/deploy.md promises of the units in deploy/systemd, read from the files: every
// service supervised (notify + watchdog, restarted on failure, a start limit), unprivileged and
// sandboxed; the robot's real-time priorities; the robot's target and its ordering.

#include <gtest/gtest.h>

#include <algorithm>
#include <fstream>
#include <regex>
#include <sstream>

#include "scratch_root.hpp"

namespace {

using duo::test::deploy_unit;
using duo::test::deploy_units;
using duo::test::UnitFile;

const std::string kDiscovery = "duo-discovery.service";  // a program of Fast DDS: no sd_notify

bool contains(const std::vector<std::string>& v, const std::string& x) {
  return std::find(v.begin(), v.end(), x) != v.end();
}

std::vector<UnitFile> services() {
  std::vector<UnitFile> out;
  for (auto& u : deploy_units()) {
    if (u.type() == "service") out.push_back(u);
  }
  return out;
}

//! The first number after `key:` in deploy/config/<file> (our configs keep one key per line).
double config_number(const std::string& file, const std::string& key) {
  std::ifstream in(std::string(DUO_SOURCE_DIR) + "/deploy/config/" + file);
  std::stringstream text;
  text << in.rdbuf();
  std::smatch m;
  const std::string s = text.str();
  if (!std::regex_search(s, m, std::regex("\\n\\s*" + key + ":\\s*([0-9.]+)"))) {
    ADD_FAILURE() << "deploy/config/" << file << ": no " << key;
    return 0;
  }
  return std::stod(m[1]);
}

TEST(UnitPromises, TheDeployFolderHoldsTheSixUnits) {
  std::vector<std::string> names;
  for (const auto& u : deploy_units()) names.push_back(u.name());
  for (const char* expected :
       {"duo-bridge@.service", "duo-controller@.service", "duo-localizer@.service",
        "duo-planner.service", "duo-discovery.service", "duo-robot@.target"}) {
    EXPECT_TRUE(contains(names, expected)) << expected;
  }
}

TEST(UnitPromises, EveryProgramOfOursIsNotifyWithAWatchdog) {
  for (const auto& u : services()) {
    if (u.name() == kDiscovery) {
      EXPECT_EQ(u.last("Service", "Type"), "exec") << u.name();
      continue;
    }
    EXPECT_EQ(u.last("Service", "Type"), "notify") << u.name();
    EXPECT_EQ(u.last("Service", "NotifyAccess"), "main") << u.name();
    EXPECT_TRUE(u.has("Service", "WatchdogSec")) << u.name();
  }
}

TEST(UnitPromises, EveryServiceRestartsOnFailureWithinAStartLimit) {
  for (const auto& u : services()) {
    EXPECT_EQ(u.last("Service", "Restart"), "on-failure") << u.name();
    EXPECT_TRUE(u.has("Service", "RestartSec")) << u.name();
    EXPECT_TRUE(u.has("Unit", "StartLimitIntervalSec")) << u.name();
    EXPECT_TRUE(u.has("Unit", "StartLimitBurst")) << u.name();
  }
}

TEST(UnitPromises, EveryServiceRunsAsDuoInTheSandbox) {
  for (const auto& u : services()) {
    EXPECT_EQ(u.last("Service", "User"), "duo") << u.name();
    EXPECT_EQ(u.last("Service", "ProtectSystem"), "strict") << u.name();
    EXPECT_EQ(u.last("Service", "NoNewPrivileges"), "yes") << u.name();
    EXPECT_EQ(u.last("Service", "PrivateTmp"), "yes") << u.name();
    EXPECT_EQ(u.last("Service", "CapabilityBoundingSet"), "") << u.name();
    EXPECT_TRUE(u.has("Service", "CapabilityBoundingSet")) << u.name();
    // Fast DDS: UDP, the interface list (netlink); sd_notify and the journal (unix).
    EXPECT_EQ(u.words("Service", "RestrictAddressFamilies"),
              (std::vector<std::string>{"AF_UNIX", "AF_INET", "AF_INET6", "AF_NETLINK"}))
        << u.name();
    // RemoveIPC= would delete the /dev/shm segments of every other program of user duo.
    EXPECT_NE(u.last("Service", "RemoveIPC"), "yes") << u.name();
  }
}

TEST(UnitPromises, EveryServiceReadsTheMachineEnvironmentAndNoProfileVariable) {
  for (const auto& u : services()) {
    EXPECT_TRUE(contains(u.values("Service", "EnvironmentFile"), "-/etc/duo/environment"))
        << u.name();
    for (const auto& e : u.values("Service", "Environment")) {
      EXPECT_EQ(e.find("FASTRTPS_DEFAULT_PROFILES_FILE"), std::string::npos) << u.name();
    }
  }
}

TEST(UnitPromises, TheRobotsProgramsRunRealTimeAtTheDocumentedPriorities) {
  const std::vector<std::pair<std::string, int>> priorities{
      {"duo-bridge@.service", 30}, {"duo-controller@.service", 30}, {"duo-localizer@.service", 20}};
  for (const auto& [name, priority] : priorities) {
    const auto u = deploy_unit(name);
    EXPECT_EQ(u.last("Service", "CPUSchedulingPolicy"), "fifo") << name;
    EXPECT_EQ(u.last("Service", "CPUSchedulingPriority"), std::to_string(priority)) << name;
    // SCHED_FIFO without CAP_SYS_NICE needs RLIMIT_RTPRIO; RestrictRealtime= forbids it.
    EXPECT_GE(std::stoi(u.last("Service", "LimitRTPRIO")), priority) << name;
    EXPECT_NE(u.last("Service", "RestrictRealtime"), "yes") << name;
  }
}

TEST(UnitPromises, TheThreadsThatRaiseThemselvesAreAllowedTo) {
  // The bridge's cycle thread asks for bridge.realtime_priority, the controller's loop thread
  // for controller.realtime_priority (0: it keeps the process's): within LimitRTPRIO, or refused.
  EXPECT_GE(std::stoi(deploy_unit("duo-bridge@.service").last("Service", "LimitRTPRIO")),
            config_number("duo-bridge.yaml", "realtime_priority"));
  EXPECT_GE(std::stoi(deploy_unit("duo-controller@.service").last("Service", "LimitRTPRIO")),
            config_number("duo-controller.yaml", "realtime_priority"));
}

TEST(UnitPromises, TheWatchdogOutlastsFourKicksAtTheDefaultStatusRates) {
  // Each program kicks with its status: the default rates of deploy/config.
  const std::vector<std::pair<std::string, double>> kick_period{
      {"duo-bridge@.service", 1 / config_number("duo-bridge.yaml", "status_rate")},
      {"duo-controller@.service", 1 / config_number("duo-controller.yaml", "status_rate_hz")},
      {"duo-localizer@.service", 1 / config_number("duo-localizer.yaml", "status_rate")},
      {"duo-planner.service", 0.2}};  // its main loop's wait (planner_service/app/main.cpp)
  for (const auto& [name, period] : kick_period) {
    EXPECT_GE(std::stod(deploy_unit(name).last("Service", "WatchdogSec")), 4 * period) << name;
  }
}

TEST(UnitPromises, TheSerialPortsStayReachable) {
  // No private /dev (it would hide the ports, and a port a replug re-creates); the device
  // cgroup lets the USB serial classes through.
  for (const char* name : {"duo-bridge@.service", "duo-localizer@.service"}) {
    const auto u = deploy_unit(name);
    EXPECT_NE(u.last("Service", "PrivateDevices"), "yes") << name;
    EXPECT_EQ(u.last("Service", "DevicePolicy"), "closed") << name;
    EXPECT_TRUE(contains(u.values("Service", "DeviceAllow"), "char-ttyUSB rw")) << name;
    EXPECT_TRUE(contains(u.values("Service", "SupplementaryGroups"), "dialout")) << name;
  }
  // The OpenCR as a USB-to-Dynamixel bridge is a CDC-ACM port.
  EXPECT_TRUE(contains(deploy_unit("duo-bridge@.service").values("Service", "DeviceAllow"),
                       "char-ttyACM rw"));
  EXPECT_NE(deploy_unit("duo-bridge@.service")
                .last("Service", "ExecStart")
                .find("--port /dev/duo-wheels"),
            std::string::npos);
  EXPECT_NE(deploy_unit("duo-localizer@.service")
                .last("Service", "ExecStart")
                .find("--port /dev/duo-lidar"),
            std::string::npos);
}

TEST(UnitPromises, TheControllerNeedsItsBridgeAndTheLocaliserFollowsIt) {
  const auto controller = deploy_unit("duo-controller@.service");
  EXPECT_TRUE(contains(controller.words("Unit", "After"), "duo-bridge@%i.service"));
  EXPECT_TRUE(contains(controller.words("Unit", "Requires"), "duo-bridge@%i.service"));
  EXPECT_FALSE(contains(controller.words("Unit", "BindsTo"), "duo-bridge@%i.service"));
  const auto localizer = deploy_unit("duo-localizer@.service");
  EXPECT_TRUE(contains(localizer.words("Unit", "After"), "duo-bridge@%i.service"));
}

TEST(UnitPromises, TheRobotTargetStartsAndStopsItsThreePrograms) {
  const auto target = deploy_unit("duo-robot@.target");
  const auto wants = target.words("Unit", "Wants");
  for (const char* program : {"duo-bridge", "duo-controller", "duo-localizer"}) {
    const std::string name = std::string(program) + "@.service";
    EXPECT_TRUE(contains(wants, std::string(program) + "@%i.service")) << program;
    // Stopping or restarting the target reaches the program.
    EXPECT_TRUE(contains(deploy_unit(name).words("Unit", "PartOf"), "duo-robot@%i.target")) << name;
    // The target's Wants= starts it: an [Install] of its own would be a second switch.
    EXPECT_FALSE(deploy_unit(name).has("Install", "WantedBy")) << name;
  }
  EXPECT_EQ(target.words("Install", "WantedBy"), (std::vector<std::string>{"multi-user.target"}));
  EXPECT_FALSE(target.has("Install", "DefaultInstance"));
}

TEST(UnitPromises, ThePlanningHostsServicesStartAtBoot) {
  for (const char* name : {"duo-planner.service", "duo-discovery.service"}) {
    EXPECT_EQ(deploy_unit(name).words("Install", "WantedBy"),
              (std::vector<std::string>{"multi-user.target"}))
        << name;
  }
}

TEST(UnitPromises, TheDiscoveryServerListensWhereTheEnvironmentSays) {
  const auto u = deploy_unit(kDiscovery);
  EXPECT_EQ(u.last("Service", "ExecStart"),
            "/usr/bin/fast-discovery-server -i 0 -l ${DUO_DISCOVERY_ADDRESS} -p "
            "${DUO_DISCOVERY_PORT}");
  const auto env = u.values("Service", "Environment");
  EXPECT_TRUE(contains(env, "DUO_DISCOVERY_ADDRESS=0.0.0.0"));
  EXPECT_TRUE(contains(env, "DUO_DISCOVERY_PORT=11811"));
  // Its clean shutdown is on SIGINT (SIGTERM kills it).
  EXPECT_EQ(u.last("Service", "KillSignal"), "SIGINT");
}

TEST(UnitFileReader, ReadsSectionsRepeatsAndContinuations) {
  const std::string path = ::testing::TempDir() + "/reader-test.service";
  std::ofstream(path) << "# comment\n[Unit]\nAfter=a b\nAfter=c\n; other comment\n\n"
                         "[Service]\nExecStart=/usr/bin/x --one \\\n    --two\nEmpty=\n";
  const UnitFile u(path);
  EXPECT_EQ(u.words("Unit", "After"), (std::vector<std::string>{"a", "b", "c"}));
  EXPECT_EQ(u.last("Service", "ExecStart"), "/usr/bin/x --one --two");
  EXPECT_TRUE(u.has("Service", "Empty"));
  EXPECT_EQ(u.last("Service", "Empty"), "");
  EXPECT_FALSE(u.has("Unit", "ExecStart"));
  EXPECT_EQ(duo::test::executables(u), (std::vector<std::string>{"/usr/bin/x"}));
  EXPECT_EQ(u.instance_name("left"), "reader-test.service");
}

TEST(UnitFileReader, RefusesALineOutsideASectionNamingIt) {
  const std::string path = ::testing::TempDir() + "/reader-bad.service";
  std::ofstream(path) << "Type=notify\n";
  try {
    const UnitFile u(path);
    FAIL() << "accepted a key outside a section";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("reader-bad.service:1:"), std::string::npos) << e.what();
  }
}

}  // namespace
