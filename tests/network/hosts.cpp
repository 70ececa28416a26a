#include "hosts.hpp"

#include <signal.h>
#include <unistd.h>

#include <cerrno>
#include <cstdlib>
#include <filesystem>
#include <sstream>
#include <stdexcept>

#include "duo/test/wait.hpp"

namespace duo::test::network {
namespace {

using namespace std::chrono_literals;
namespace fs = std::filesystem;

constexpr const char* kPrefix = "duo-test-";

std::string first_line(const std::string& text) { return text.substr(0, text.find('\n')); }

// Names of the namespaces `ip netns list` shows.
std::vector<std::string> namespaces() {
  std::vector<std::string> out;
  std::istringstream in(shell("ip netns list").out);
  for (std::string line; std::getline(in, line);) {
    const std::string name = line.substr(0, line.find(' '));
    if (!name.empty()) out.push_back(name);
  }
  return out;
}

// Namespaces of ours whose run was killed before it could remove them: the pid in the name is
// gone (a live pid's are another run's, or ours).
void remove_stale_namespaces() {
  for (const auto& name : namespaces()) {
    if (name.rfind(kPrefix, 0) != 0) continue;
    const std::string rest = name.substr(std::string(kPrefix).size());
    const pid_t pid = static_cast<pid_t>(std::atol(rest.substr(0, rest.find('-')).c_str()));
    if (pid <= 0 || pid == ::getpid()) continue;
    if (::kill(pid, 0) != 0 && errno == ESRCH) {
      // What that run started and could not stop (its programs were its children).
      shell("for p in $(ip netns pids " + name + "); do kill -9 $p; done; ip netns del " + name);
    }
  }
}

void must(const std::string& command) {
  const auto r = shell(command);
  if (r.exit_code != 0) {
    throw std::runtime_error("`" + command + "` failed: " + first_line(r.err + r.out));
  }
}

}  // namespace

RunResult shell(const std::string& command, std::chrono::milliseconds timeout) {
  return test::run({"/bin/sh", "-c", command}, timeout);
}

std::string find_program(const std::string& program) {
  std::string path = std::getenv("PATH") ? std::getenv("PATH") : "";
  path += ":/usr/sbin:/sbin:/usr/bin:/bin";
  std::istringstream dirs(path);
  for (std::string dir; std::getline(dirs, dir, ':');) {
    const fs::path candidate = fs::path(dir) / program;
    if (!dir.empty() && ::access(candidate.c_str(), X_OK) == 0) return candidate.string();
  }
  return "";
}

std::string cannot_make_hosts() {
  if (::geteuid() != 0) return "not root: network namespaces need root (ip netns add)";
  for (const char* p : {"ip", "nsenter", "unshare"}) {
    if (find_program(p).empty()) return std::string("no `") + p + "` on this machine";
  }
  const std::string probe = std::string(kPrefix) + std::to_string(::getpid()) + "-probe";
  const auto r = shell("ip netns add " + probe + " && ip -n " + probe +
                       " link add eth0 type veth peer name eth1 && ip -n " + probe +
                       " link add br0 type bridge");
  shell("ip netns del " + probe);
  if (r.exit_code != 0) {
    return "cannot make a network namespace with a veth pair and a bridge here: " +
           first_line(r.err + r.out);
  }
  return "";
}

Hosts::Hosts(const std::vector<std::string>& names, const std::vector<int>& addresses)
    : prefix_(std::string(kPrefix) + std::to_string(::getpid()) + "-") {
  if (names.size() != addresses.size()) throw std::invalid_argument("Hosts: one address a name");
  remove_stale_namespaces();
  remove_namespaces();  // an earlier Hosts of this process that could not finish
  try {
    const std::string sw = prefix_ + "switch";
    must("ip netns add " + sw + " && ip -n " + sw + " link add br0 type bridge && ip -n " + sw +
         " link set br0 up");
    for (std::size_t i = 0; i < names.size(); ++i) {
      Host h;
      h.netns = prefix_ + names[i];
      h.address = "10.231.1." + std::to_string(addresses[i]);
      const std::string port = "v-" + names[i];
      must("ip netns add " + h.netns + " && ip link add eth0 netns " + h.netns +
           " type veth peer name " + port + " netns " + sw + " && ip -n " + sw + " link set dev " +
           port + " master br0 && ip -n " + sw + " link set dev " + port + " up && ip -n " +
           h.netns + " addr add " + h.address + "/24 dev eth0 && ip -n " + h.netns +
           " link set eth0 up && ip -n " + h.netns + " link set lo up");
      // The host's own /dev/shm: a mount namespace kept by a process that waits on its stdin;
      // every program of the host enters it (and the netns) with nsenter.
      h.holder = std::make_unique<Process>(std::vector<std::string>{
          "/bin/sh", "-c",
          "exec ip netns exec " + h.netns +
              " unshare --mount --propagation private sh -c 'mount -t tmpfs -o size=256m tmpfs "
              "/dev/shm && echo ready && exec cat'"});
      Process& holder = *h.holder;
      if (!wait_until([&] { return holder.out().find("ready") != std::string::npos; }, 10s)) {
        throw std::runtime_error("host " + names[i] +
                                 ": no private /dev/shm: " + first_line(holder.err()));
      }
      hosts_.emplace(names[i], std::move(h));
    }
  } catch (...) {
    hosts_.clear();
    remove_namespaces();
    throw;
  }
}

Hosts::~Hosts() {
  stop_all(5s);
  hosts_.clear();  // the holders: their mount namespaces go with them
  remove_namespaces();
}

void Hosts::remove_namespaces() {
  for (const auto& name : namespaces()) {
    if (name.rfind(prefix_, 0) == 0) shell("ip netns del " + name);
  }
}

std::vector<std::string> Hosts::enter(const Host& h) {
  std::vector<std::string> out{
      find_program("nsenter"), "-t", std::to_string(h.holder->pid()), "-m", "-n", "--"};
  // A test killed by its timeout takes its programs with it (else they would run on in the
  // namespaces; the next run's cleanup would still find them).
  if (const auto setpriv = find_program("setpriv"); !setpriv.empty()) {
    out.insert(out.end(), {setpriv, "--pdeathsig", "KILL", "--"});
  }
  return out;
}

Hosts::Host& Hosts::host(const std::string& name) {
  const auto it = hosts_.find(name);
  if (it == hosts_.end()) throw std::invalid_argument("no host " + name);
  return it->second;
}
const Hosts::Host& Hosts::host(const std::string& name) const {
  const auto it = hosts_.find(name);
  if (it == hosts_.end()) throw std::invalid_argument("no host " + name);
  return it->second;
}

std::string Hosts::address(const std::string& name) const { return host(name).address; }
std::string Hosts::netns(const std::string& name) const { return host(name).netns; }

Process& Hosts::start(const std::string& name, std::vector<std::string> argv,
                      std::map<std::string, std::string> env) {
  const Host& h = host(name);
  std::vector<std::string> full = enter(h);
  full.insert(full.end(), argv.begin(), argv.end());
  processes_.push_back(std::make_unique<Process>(std::move(full), std::move(env)));
  return *processes_.back();
}

RunResult Hosts::run(const std::string& name, std::vector<std::string> argv,
                     std::chrono::milliseconds timeout, std::map<std::string, std::string> env) {
  const Host& h = host(name);
  std::vector<std::string> full = enter(h);
  full.insert(full.end(), argv.begin(), argv.end());
  return test::run(std::move(full), timeout, std::move(env));
}

RunResult Hosts::exec(const std::string& name, const std::string& command) {
  return shell("ip netns exec " + netns(name) + " sh -c '" + command + "'");
}

long long Hosts::tx_bytes(const std::string& name) {
  return std::atoll(exec(name, "cat /sys/class/net/eth0/statistics/tx_bytes").out.c_str());
}
long long Hosts::rx_bytes(const std::string& name) {
  return std::atoll(exec(name, "cat /sys/class/net/eth0/statistics/rx_bytes").out.c_str());
}

void Hosts::stop_all(std::chrono::milliseconds grace) {
  for (auto& p : processes_) p->signal(SIGTERM);
  for (auto& p : processes_) {
    if (!p->wait(grace)) p->signal(SIGKILL);
  }
  processes_.clear();  // reaps
}

}  // namespace duo::test::network
