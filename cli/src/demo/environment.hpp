#pragma once
// Where the demo finds what it runs: the programs next to `duo`, the scenario, a DDS domain of
// its own.

#include <filesystem>
#include <string>

namespace duo::cli::demo {

//! The directory of the running `duo` (build/bin): the other programs live there too.
std::filesystem::path program_dir();

//! A scenario path as given, relative to the current directory; failing that, a relative path
//! is tried against the source tree `duo` was built in (build/bin/../..), so the default
//! works from anywhere inside a build. Throws std::invalid_argument naming both places.
std::filesystem::path find_scenario(const std::string& given);

//! A DDS domain id no other `duo demo` on this machine holds: an flock on
//! /tmp/tetherduo-demo-domain-<id>.lock over [10, 99] (ids the test leases leave free),
//! released when the claim (or the process) dies.
class DomainClaim {
 public:
  DomainClaim();  // throws std::runtime_error when every id is taken
  ~DomainClaim();
  DomainClaim(const DomainClaim&) = delete;
  DomainClaim& operator=(const DomainClaim&) = delete;
  int id() const { return id_; }

 private:
  int id_{-1};
  int fd_{-1};
};

}  // namespace duo::cli::demo
