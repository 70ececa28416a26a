#include "duo/common/dds_profile.hpp"

#include <cstdlib>
#include <mutex>

#include "duo/common/machine_environment.hpp"

namespace duo::app {
namespace {

constexpr const char* kVariable = "DUO_DDS_PROFILE";

std::mutex g_mutex;
std::optional<DdsProfile> g_profile;

}  // namespace

std::optional<DdsProfile> resolve_dds_profile(const std::optional<std::string>& flag) {
  if (flag && !flag->empty()) return DdsProfile{*flag, "--dds-profile"};
  if (const char* v = std::getenv(kVariable); v != nullptr && *v != '\0') {
    return DdsProfile{v, kVariable};
  }
  if (auto v = machine_setting(kVariable); v && !v->empty()) {
    return DdsProfile{*v, machine_environment_path()};
  }
  return std::nullopt;
}

void set_dds_profile(std::optional<DdsProfile> profile) {
  std::lock_guard lock(g_mutex);
  g_profile = std::move(profile);
}

std::optional<DdsProfile> dds_profile() {
  std::lock_guard lock(g_mutex);
  return g_profile;
}

std::string describe(const std::optional<DdsProfile>& profile) {
  if (!profile) return "none (Fast DDS's defaults)";
  return profile->path + " (from " + profile->source + ")";
}

}  // namespace duo::app
