#pragma once
// Where the demo finds what it runs: the programs next to `duo`, the scenario, a DDS domain of
// its own.

#include <filesystem>
#include <string>

#include "duo/common/domain_lock.hpp"

namespace duo::cli::demo {

//! The directory of the running `duo` (build/bin): the other programs live there too.
std::filesystem::path program_dir();

//! A scenario path as given, relative to the current directory; failing that, a relative path
//! is tried against the source tree `duo` was built in (build/bin/../..), so the default
//! works from anywhere inside a build. Throws std::invalid_argument naming both places.
std::filesystem::path find_scenario(const std::string& given);

//! A DDS domain id no other `duo demo` on this machine holds, in [10, 99] (ids the test
//! leases leave free); released when the claim (or the process) dies.
class DomainClaim : public app::DomainLock {
 public:
  DomainClaim() : app::DomainLock(10, 99, "demo") {}  // throws when every id is taken
};

}  // namespace duo::cli::demo
