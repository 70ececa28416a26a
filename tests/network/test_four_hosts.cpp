// TetherDuo across hosts through a Fast DDS Discovery Server (deploy/dds/discovery-*.xml,
// docs/operations.md "Discovery across hosts"): four hosts made of network namespaces
// (hosts.hpp), each with its own /dev/shm, on a switch of their own:
//   planner 10.231.1.1  fast-discovery-server, duo-planner, duo-sim (its ptys are files, which
//                       the robots' hosts open as a Pi opens its serial lines)
//   left    10.231.1.11 duo-bridge, duo-controller, duo-localizer for the left robot
//   right   10.231.1.12 the same for the right robot
//   laptop  10.231.1.21 `duo` only: `duo service list`, `duo plan --remote`, `duo mission run`
// Every program takes its domain and profile from its host's environment file (as
// /etc/duo/environment), none from its command line: the robots and the planner are CLIENTs,
// the laptop's `duo` a SUPER_CLIENT. Multicast cannot help: the discovery profiles use none,
// and each host's traffic leaves by its eth0 only.
//
// Then the same with 10 % packet loss on the left robot's link, both ways (tc netem, else
// nftables): its reliable statuses keep reaching the laptop, and the mission either
// completes or ends stopped with a stated reason and the wheels at zero torque.

#include <gtest/gtest.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>
#include <vector>

#include "duo/test/domain.hpp"
#include "duo/test/process.hpp"
#include "duo/test/wait.hpp"
#include "hosts.hpp"
#include "mcap_count.hpp"

namespace duo::test::network {
namespace {

using namespace std::chrono_literals;
namespace fs = std::filesystem;
using nlohmann::json;

const fs::path kOpen3 = fs::path(DUO_SOURCE_DIR) / "scenarios" / "open-3.yaml";
const fs::path kProfiles = fs::path(DUO_SOURCE_DIR) / "deploy" / "dds";
constexpr const char* kPlaceholder = "192.168.50.1";  // the shipped profiles' server address

json read_json(const fs::path& file) {
  std::ifstream in(file);
  return json::parse(in);
}

std::string slurp(const fs::path& file) {
  std::ifstream in(file);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

// A shipped discovery profile with the server's address filled in, as the admin edits it.
fs::path profile_for(const fs::path& dir, const std::string& name, const std::string& server) {
  std::string xml = slurp(kProfiles / name);
  const auto at = xml.find(std::string("<address>") + kPlaceholder + "</address>");
  if (at == std::string::npos) ADD_FAILURE() << name << " names no placeholder " << kPlaceholder;
  xml.replace(at + 9, std::string(kPlaceholder).size(), server);
  const fs::path out = dir / name;
  std::ofstream(out) << xml;
  return out;
}

// The preflight line of `check` in a mission's stderr ("" when there is none).
std::string preflight_line(const std::string& err, const std::string& check) {
  std::istringstream in(err);
  for (std::string line; std::getline(in, line);) {
    if (line.find("preflight " + check + " ") != std::string::npos) return line;
  }
  return "";
}

// The wheel torques of the simulator's last trace line (empty before the first).
std::vector<double> last_torques(const fs::path& trace) {
  std::ifstream in(trace);
  std::string line, last;
  while (std::getline(in, line)) {
    if (line.find("\"wheel_torque\"") != std::string::npos) last = line;
  }
  std::vector<double> out;
  const json j = json::parse(last, nullptr, false);
  if (j.is_discarded()) return out;
  for (const char* robot : {"left", "right"}) {
    for (const auto& v : j[robot]["wheel_torque"]) out.push_back(v.get<double>());
  }
  return out;
}

// 10 % loss both ways on `host`'s link: netem on its eth0 and on its switch port, else
// nftables in its namespace. "" when done, else why not.
std::string add_loss(Hosts& hosts, const std::string& host) {
  const std::string sw = hosts.switch_netns();
  const auto netem = shell("ip netns exec " + hosts.netns(host) +
                           " tc qdisc add dev eth0 root netem loss 10% && ip netns exec " + sw +
                           " tc qdisc add dev v-" + host + " root netem loss 10%");
  if (netem.exit_code == 0) return "";
  const std::string why_netem = netem.err.substr(0, netem.err.find('\n'));
  shell("ip netns exec " + hosts.netns(host) + " tc qdisc del dev eth0 root");
  if (find_program("nft").empty()) {
    return "no tc netem (" + why_netem + ") and no nft to drop packets with";
  }
  const auto nft = hosts.exec(
      host,
      "nft add table inet duo_loss && "
      "nft add chain inet duo_loss out { type filter hook output priority 0 \\; } && "
      "nft add chain inet duo_loss in { type filter hook input priority 0 \\; } && "
      "nft add rule inet duo_loss out oifname eth0 numgen random mod 100 \\< 10 counter drop && "
      "nft add rule inet duo_loss in iifname eth0 numgen random mod 100 \\< 10 counter drop");
  if (nft.exit_code != 0) {
    return "no tc netem (" + why_netem +
           ") and nft failed: " + nft.err.substr(0, nft.err.find('\n'));
  }
  return "";
}

// Packets the loss dropped on `host`'s link so far.
long long dropped(Hosts& hosts, const std::string& host) {
  long long total = 0;
  const auto add_numbers_after = [&](const std::string& text, const std::string& word) {
    for (auto at = text.find(word); at != std::string::npos; at = text.find(word, at + 1)) {
      total += std::atoll(text.c_str() + at + word.size());
    }
  };
  add_numbers_after(hosts.exec(host, "tc -s qdisc show dev eth0").out, "dropped ");
  add_numbers_after(
      shell("ip netns exec " + hosts.switch_netns() + " tc -s qdisc show dev v-" + host).out,
      "dropped ");
  add_numbers_after(hosts.exec(host, "nft list table inet duo_loss 2>/dev/null").out,
                    "counter packets ");
  return total;
}

class FourHosts : public ::testing::Test {
 protected:
  void SetUp() override {
    if (const auto why = cannot_make_hosts(); !why.empty()) GTEST_SKIP() << why;
    if (find_program("fast-discovery-server").empty()) {
      GTEST_SKIP() << "no fast-discovery-server (Debian package fastdds-tools)";
    }
    dir_ = fs::temp_directory_path() / ("duo-four-hosts-" + std::to_string(::getpid()));
    fs::remove_all(dir_);
    fs::create_directories(dir_ / "pty");
    hosts_ = std::make_unique<Hosts>(std::vector<std::string>{"planner", "left", "right", "laptop"},
                                     std::vector<int>{1, 11, 12, 21});
    const std::string server = hosts_->address("planner");
    const fs::path client = profile_for(dir_, "discovery-client.xml", server);
    const fs::path super = profile_for(dir_, "discovery-super-client.xml", server);
    for (const char* host : {"planner", "left", "right", "laptop"}) {
      const fs::path file = dir_ / (std::string(host) + ".environment");
      std::ofstream(file) << "# " << host
                          << "'s /etc/duo/environment\nDUO_DOMAIN_ID=" << domain_.id()
                          << "\nDUO_DDS_PROFILE=\""
                          << (std::string(host) == "laptop" ? super : client).string() << "\"\n";
      // Nothing from this machine's own environment: each host's file says it all.
      env_[host] = {{"DUO_ENVIRONMENT_FILE", file.string()},
                    {"DUO_DDS_PROFILE", ""},
                    {"DUO_DOMAIN_ID", ""},
                    {"ROS_DOMAIN_ID", ""}};
    }
  }

  void TearDown() override {
    hosts_.reset();
    if (!HasFailure()) fs::remove_all(dir_);
  }

  Process& start(const std::string& host, std::vector<std::string> argv) {
    return hosts_->start(host, std::move(argv), env_[host]);
  }
  RunResult duo(std::vector<std::string> args, std::chrono::seconds timeout) {
    args.insert(args.begin(), bin("duo"));
    return hosts_->run("laptop", std::move(args), timeout, env_["laptop"]);
  }

  //! The discovery server and the planning service on the planner host; then a plan from the
  //! laptop through the service.
  void start_planning() {
    Process& server = start("planner", {find_program("fast-discovery-server"), "-i", "0", "-l",
                                        hosts_->address("planner"), "-p", "11811"});
    ASSERT_TRUE(wait_until(
        [&] { return server.out().find("Server is running") != std::string::npos; }, 10s))
        << server.out() << server.err();
    start("planner", {bin("duo-planner")});
    const auto plan =
        duo({"plan", kOpen3.string(), "--remote", "--out", plan_file().string()}, 120s);
    ASSERT_EQ(plan.exit_code, 0) << plan.out << plan.err;
    ASSERT_EQ(read_json(plan_file())["status"], "ok");
  }

  //! duo-sim on the planner host; per robot host its bridge, controller and localiser; until
  //! both localisers track.
  void start_robots() {
    std::ostringstream net;
    net.precision(17);
    net << read_json(plan_file())["net_length"].get<double>();
    Process& sim = start("planner", {bin("duo-sim"), kOpen3.string(), "--net-length", net.str(),
                                     "--pty-dir", (dir_ / "pty").string(), "--trace",
                                     trace().string(), "--speed", "1", "--no-pose"});
    ASSERT_TRUE(wait_until([&] { return sim.out().find("ready") != std::string::npos; }, 30s))
        << sim.err();
    std::vector<Process*> localizers;
    for (const std::string robot : {"left", "right"}) {
      start(robot,
            {bin("duo-bridge"), "--robot", robot, "--port", (dir_ / "pty" / robot).string()});
      start(robot, {bin("duo-controller"), "--robot", robot, "--net-length", net.str()});
      localizers.push_back(&start(
          robot, {bin("duo-localizer"), "--robot", robot, "--port",
                  (dir_ / "pty" / (robot + "-lidar")).string(), "--scenario", kOpen3.string()}));
    }
    for (Process* l : localizers) {
      ASSERT_TRUE(wait_until([&] { return l->err().find("tracking: ") != std::string::npos; }, 30s))
          << l->err();
    }
  }

  //! `duo mission run` from the laptop. A refusal while discovery is still completing
  //! (nothing published: exit 2) is tried again until the stack is fully seen, up to 30 s.
  RunResult mission(const std::string& name) {
    RunResult r;
    const auto deadline = std::chrono::steady_clock::now() + 30s;
    do {
      r = duo({"mission", "run", plan_file().string(), "--scenario", kOpen3.string(), "--out",
               (dir_ / name).string()},
              120s);
    } while (r.exit_code == 2 && r.err.find("nothing was published") != std::string::npos &&
             std::chrono::steady_clock::now() < deadline);
    return r;
  }

  fs::path plan_file() const { return dir_ / "open-3.plan.json"; }
  fs::path trace() const { return dir_ / "trace.jsonl"; }

  DomainLease domain_;
  fs::path dir_;
  std::unique_ptr<Hosts> hosts_;
  std::map<std::string, std::map<std::string, std::string>> env_;
};

TEST_F(FourHosts, EveryProgramFindsTheOthersAndTheLaptopRunsAMission) {
  ASSERT_NO_FATAL_FAILURE(start_planning());
  ASSERT_NO_FATAL_FAILURE(start_robots());

  // The laptop sees every service of every host (a SUPER_CLIENT is told all the server knows).
  const auto services = duo({"service", "list", "--wait", "3"}, 30s);
  EXPECT_EQ(services.exit_code, 0) << services.err;
  for (const char* s :
       {"/duo/plan", "/duo/sim/reset", "/duo/left/controller/clock", "/duo/left/bridge/clock",
        "/duo/right/controller/clock", "/duo/right/bridge/clock"}) {
    EXPECT_NE(services.out.find(s), std::string::npos) << s << " not in:\n" << services.out;
  }

  // Multicast off: no host joined the domain's discovery group (simple discovery's 239.255.0.1).
  for (const char* host : {"planner", "left", "right", "laptop"}) {
    const auto groups = hosts_->exec(host, "ip maddr show dev eth0");
    EXPECT_EQ(groups.exit_code, 0) << groups.err;
    EXPECT_EQ(groups.out.find("239.255.0.1"), std::string::npos) << host << ":\n" << groups.out;
  }

  const long long left_sent = hosts_->tx_bytes("left");
  const long long laptop_got = hosts_->rx_bytes("laptop");
  const auto r = mission("m1");
  ASSERT_EQ(r.exit_code, 0) << r.out << r.err;
  const json report = read_json(dir_ / "m1" / "report.json");
  EXPECT_EQ(report["success"], true) << report.dump(2);
  EXPECT_EQ(report["objects"]["delivered"], 3) << report.dump(2);
  for (const char* check :
       {"bridge-left", "bridge-right", "controller-left", "controller-right", "pose-left",
        "pose-right", "clock controller-left", "clock bridge-right"}) {
    EXPECT_NE(preflight_line(r.err, check).find(" ok "), std::string::npos) << check << ":\n"
                                                                            << r.err;
  }
  // What the laptop heard came over the wire: the robots' statuses and poses crossed the
  // veths (each host has its own /dev/shm, so shared memory cannot have carried them).
  EXPECT_GT(hosts_->tx_bytes("left") - left_sent, 100000);
  EXPECT_GT(hosts_->rx_bytes("laptop") - laptop_got, 100000);
  const auto counts = count_messages(dir_ / "m1" / "mission.mcap");
  for (const char* topic : {"/duo/left/bridge_status", "/duo/right/bridge_status",
                            "/duo/left/controller_status", "/duo/left/pose"}) {
    EXPECT_GT(counts.count(topic) ? counts.at(topic) : 0, 50) << topic;
  }
}

TEST_F(FourHosts, TenPercentLossOnOneRobotsLinkNeverDrivesBlind) {
  ASSERT_NO_FATAL_FAILURE(start_planning());
  ASSERT_NO_FATAL_FAILURE(start_robots());
  if (const auto why = add_loss(*hosts_, "left"); !why.empty()) {
    GTEST_SKIP() << "cannot make a lossy link here: " << why;
  }
  const auto r = mission("lossy");
  const long long drops = dropped(*hosts_, "left");
  EXPECT_GT(drops, 0) << "the loss dropped nothing";
  if (r.exit_code == 2) {
    // Refused by its preflight for 30 s, naming the lossy robot, with nothing published: safe
    // too (measured: 1 run in 12, every left clock exchange unanswered). Nothing may move.
    EXPECT_NE(r.err.find("nothing was published"), std::string::npos) << r.err;
    bool named_left = false;
    for (const char* check : {"bridge-left", "controller-left", "pose-left",
                              "clock controller-left", "clock bridge-left"}) {
      named_left = named_left || preflight_line(r.err, check).find("FAILED") != std::string::npos;
    }
    EXPECT_TRUE(named_left) << r.err;
    for (double torque : last_torques(trace())) EXPECT_EQ(torque, 0.0) << "driven, unplanned";
    GTEST_SKIP() << "the mission never started over the lossy link (refused by its preflight): "
                 << r.err.substr(r.err.find("preflight"), 400);
  }
  ASSERT_EQ(r.exit_code == 0 || r.exit_code == 1, true) << r.exit_code << "\n" << r.out << r.err;
  const json report = read_json(dir_ / "lossy" / "report.json");
  if (r.exit_code == 0) {
    EXPECT_EQ(report["success"], true) << report.dump(2);
  } else {
    // Ended stopped, saying why: a fault or a stale status ends a mission with /duo/stop.
    EXPECT_EQ(report["success"], false) << report.dump(2);
    ASSERT_FALSE(report["failures"].empty()) << report.dump(2);
    for (const auto& f : report["failures"]) {
      EXPECT_EQ(f.get<std::string>().find("did not report zero torque"), std::string::npos) << f;
    }
  }
  // Either way no wheel is driven afterwards: done (zero torque) or stopped.
  EXPECT_TRUE(wait_until(
      [&] {
        const auto t = last_torques(trace());
        return t.size() == 4 && t[0] == 0.0 && t[1] == 0.0 && t[2] == 0.0 && t[3] == 0.0;
      },
      5s, 20ms))
      << "wheels still driven after the mission";
  // The lossy robot's reliable statuses kept coming to the end, about as many as the other
  // robot's. Counted over the span both robots' recordings cover, less its last second: the
  // laptop discovers the lossy robot's writers later, and a sample lost in that last second
  // may still have been under repair (a heartbeat, 100 ms, and a round trip) at the stop.
  const auto times = publish_times(dir_ / "lossy" / "mission.mcap");
  for (const char* status : {"bridge_status", "controller_status"}) {
    const auto& left = times.at(std::string("/duo/left/") + status);
    const auto& right = times.at(std::string("/duo/right/") + status);
    ASSERT_FALSE(left.empty() || right.empty()) << status;
    const auto [left_first, left_last] = std::minmax_element(left.begin(), left.end());
    const auto [right_first, right_last] = std::minmax_element(right.begin(), right.end());
    constexpr std::uint64_t kSecond = 1'000'000'000;
    EXPECT_GE(*left_last + kSecond, *right_last) << status << ": the lossy robot's went quiet";
    const std::uint64_t from = std::max(*left_first, *right_first);
    const std::uint64_t to = std::min(*left_last, *right_last) - kSecond;
    const auto in_span = [&](const std::vector<std::uint64_t>& t) {
      return std::count_if(t.begin(), t.end(),
                           [&](std::uint64_t x) { return x >= from && x <= to; });
    };
    const long long l = in_span(left), r = in_span(right);
    EXPECT_GE(r, 10) << status;  // a mission stopped at once still spans preflight's seconds
    EXPECT_GE(10 * l, 8 * r) << status << ": left " << l << ", right " << r;
  }
  std::cerr << "lossy link: " << drops << " packets dropped; mission exit " << r.exit_code
            << " after " << report["duration_s"].dump() << " s of the plan"
            << (r.exit_code == 0 ? "" : ", " + report["failures"][0].get<std::string>()) << "\n";
}

}  // namespace
}  // namespace duo::test::network
