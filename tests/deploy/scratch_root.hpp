#pragma once
// What the unit tests share: the unit files of deploy/systemd, and a scratch root for
// `systemd-analyze --root=`: the host's own system units (sysinit.target and the other units
// ours are ordered against), ours in /lib/systemd/system as the packages install them, and a
// stub executable at every path our units execute (verify refuses a unit whose program is
// missing, and the programs are not installed on the build machine).

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "unit_file.hpp"

namespace duo::test {

//! Every file in deploy/systemd, sorted by name.
std::vector<UnitFile> deploy_units();
//! The one called `name` (throws std::runtime_error when there is none).
UnitFile deploy_unit(const std::string& name);

//! `name` on PATH, or nullopt.
std::optional<std::string> find_program(const std::string& name);

//! The programs a unit runs: the first word of each Exec*= line, prefixes (-@:+!) dropped.
std::vector<std::string> executables(const UnitFile& unit);

class ScratchRoot {
 public:
  ScratchRoot();  // throws std::runtime_error naming what it could not create
  ~ScratchRoot();
  ScratchRoot(const ScratchRoot&) = delete;
  ScratchRoot& operator=(const ScratchRoot&) = delete;
  const std::filesystem::path& path() const { return path_; }

 private:
  std::filesystem::path path_;
};

}  // namespace duo::test
