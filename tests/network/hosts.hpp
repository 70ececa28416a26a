#pragma once
// Hosts made of network namespaces, for tests of TetherDuo across machines: each host a netns
// with one interface (eth0) on a private test range, plugged into a switch (a bridge in a
// namespace of its own), so nothing reaches the machine's own network; and each its own
// /dev/shm, as separate machines have, or Fast DDS's shared-memory transport would carry the
// traffic between "hosts" (it does not care about network namespaces).

#include <sys/types.h>

#include <chrono>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "duo/test/process.hpp"

namespace duo::test::network {

//! Why hosts cannot be made here ("" when they can): not root, no `ip netns`, no veth or bridge.
std::string cannot_make_hosts();

//! A shell command to its end (one line of sh), its exit code and output.
RunResult shell(const std::string& command,
                std::chrono::milliseconds timeout = std::chrono::seconds(10));

class Hosts {
 public:
  //! Namespaces "duo-test-<pid>-<name>" for each name, and "duo-test-<pid>-switch"; host i
  //! gets 10.231.1.<addresses[i]>/24. Removes first what killed earlier runs left (names
  //! "duo-test-<pid>-..." whose pid is gone). Throws std::runtime_error naming the step.
  Hosts(const std::vector<std::string>& names, const std::vector<int>& addresses);
  ~Hosts();  // stops every process, removes every namespace
  Hosts(const Hosts&) = delete;
  Hosts& operator=(const Hosts&) = delete;

  std::string address(const std::string& host) const;              // "10.231.1.1"
  std::string netns(const std::string& host) const;                // "duo-test-4242-planner"
  std::string switch_netns() const { return prefix_ + "switch"; }  // host <name> on v-<name>

  //! Starts `argv` (argv[0] a path) on `host`: in its network namespace and its /dev/shm.
  Process& start(const std::string& host, std::vector<std::string> argv,
                 std::map<std::string, std::string> env = {});
  //! Runs `argv` on `host` to its end (or the timeout).
  RunResult run(const std::string& host, std::vector<std::string> argv,
                std::chrono::milliseconds timeout, std::map<std::string, std::string> env = {});
  //! A shell command inside `host`'s network namespace (`ip netns exec`).
  RunResult exec(const std::string& host, const std::string& command);

  //! Bytes `host` has sent and received on its eth0.
  long long tx_bytes(const std::string& host);
  long long rx_bytes(const std::string& host);

  //! Stops (SIGTERM, then SIGKILL after `grace`) and forgets every process started so far.
  void stop_all(std::chrono::milliseconds grace);

 private:
  struct Host {
    std::string netns;
    std::string address;
    std::unique_ptr<Process> holder;  // keeps the host's mount namespace (its /dev/shm)
  };
  static std::vector<std::string> enter(const Host& h);  // nsenter ... -- (the host's)
  Host& host(const std::string& name);
  const Host& host(const std::string& name) const;
  void remove_namespaces();

  std::string prefix_;
  std::map<std::string, Host> hosts_;
  std::vector<std::unique_ptr<Process>> processes_;
};

//! Finds `program` on PATH (and /usr/sbin, /sbin); "" when absent.
std::string find_program(const std::string& program);

}  // namespace duo::test::network
