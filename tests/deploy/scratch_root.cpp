#include "scratch_root.hpp"

#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <cstdlib>
#include <fstream>
#include <sstream>
#include <stdexcept>

#ifndef DUO_SOURCE_DIR
#error "DUO_SOURCE_DIR must be defined by the build"
#endif

namespace duo::test {
namespace fs = std::filesystem;

std::vector<UnitFile> deploy_units() {
  std::vector<fs::path> paths;
  for (const auto& e : fs::directory_iterator(fs::path(DUO_SOURCE_DIR) / "deploy/systemd")) {
    if (e.is_regular_file()) paths.push_back(e.path());
  }
  std::sort(paths.begin(), paths.end());
  return {paths.begin(), paths.end()};
}

UnitFile deploy_unit(const std::string& name) {
  for (auto& u : deploy_units()) {
    if (u.name() == name) return u;
  }
  throw std::runtime_error("deploy/systemd/" + name + ": no such unit");
}

std::optional<std::string> find_program(const std::string& name) {
  const char* path = std::getenv("PATH");
  std::istringstream dirs(path ? path : "/usr/bin:/bin");
  for (std::string dir; std::getline(dirs, dir, ':');) {
    const fs::path candidate = fs::path(dir) / name;
    if (::access(candidate.c_str(), X_OK) == 0) return candidate.string();
  }
  return std::nullopt;
}

std::vector<std::string> executables(const UnitFile& unit) {
  std::vector<std::string> out;
  for (const char* key :
       {"ExecStartPre", "ExecStart", "ExecStartPost", "ExecReload", "ExecStop", "ExecStopPost"}) {
    for (const auto& line : unit.values("Service", key)) {
      std::string program = line.substr(0, line.find_first_of(" \t"));
      program.erase(0, program.find_first_not_of("-@:+!"));
      if (!program.empty()) out.push_back(program);
    }
  }
  return out;
}

ScratchRoot::ScratchRoot() {
  std::string tmpl = (fs::temp_directory_path() / "duo-units-XXXXXX").string();
  if (::mkdtemp(tmpl.data()) == nullptr) throw std::runtime_error("mkdtemp " + tmpl + " failed");
  path_ = tmpl;
  const fs::path units = path_ / "lib/systemd/system";
  fs::create_directories(units);
  // The host's units: ours want and order against network-online.target, multi-user.target,
  // and every service pulls in sysinit.target and basic.target.
  for (const char* host : {"/usr/lib/systemd/system", "/lib/systemd/system"}) {
    if (fs::is_directory(host)) {
      fs::copy(host, units,
               fs::copy_options::recursive | fs::copy_options::copy_symlinks |
                   fs::copy_options::skip_existing);
      break;
    }
  }
  for (const auto& unit : deploy_units()) {
    fs::copy_file(fs::path(DUO_SOURCE_DIR) / "deploy/systemd" / unit.name(), units / unit.name(),
                  fs::copy_options::overwrite_existing);
    for (const auto& program : executables(unit)) {
      const fs::path stub = path_ / fs::path(program).relative_path();
      fs::create_directories(stub.parent_path());
      std::ofstream(stub) << "#!/bin/sh\nexit 0\n";
      fs::permissions(stub, fs::perms::owner_all | fs::perms::group_read | fs::perms::group_exec |
                                fs::perms::others_read | fs::perms::others_exec);
    }
  }
}

ScratchRoot::~ScratchRoot() {
  std::error_code ec;
  fs::remove_all(path_, ec);
}

}  // namespace duo::test
