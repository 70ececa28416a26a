#include "duo/common/dds_security.hpp"

#include <cstdlib>
#include <mutex>

#include "duo/common/machine_environment.hpp"

namespace duo::app {
namespace {

constexpr const char* kVariable = "DUO_SECURITY";

std::mutex g_mutex;
std::optional<DdsSecurity> g_security;
std::string g_default_identity;

std::optional<DdsSecurity> named(const std::string& keystore, const std::string& source,
                                 const std::string& identity) {
  if (keystore == kSecurityOff) return std::nullopt;
  return DdsSecurity{keystore, identity, source};
}

}  // namespace

std::optional<DdsSecurity> resolve_dds_security(const std::optional<std::string>& flag,
                                                const std::string& identity) {
  if (flag && !flag->empty()) return named(*flag, "--security", identity);
  if (const char* v = std::getenv(kVariable); v != nullptr && *v != '\0') {
    return named(v, kVariable, identity);
  }
  if (auto v = machine_setting(kVariable); v && !v->empty()) {
    return named(*v, machine_environment_path(), identity);
  }
  return std::nullopt;
}

void set_dds_security(std::optional<DdsSecurity> security) {
  std::lock_guard lock(g_mutex);
  g_security = std::move(security);
}

void set_default_identity(const std::string& identity) {
  std::lock_guard lock(g_mutex);
  g_default_identity = identity;
}

std::optional<DdsSecurity> dds_security() {
  std::lock_guard lock(g_mutex);
  auto s = g_security;
  if (s && s->identity.empty()) s->identity = g_default_identity;
  return s;
}

std::string describe_security(const std::optional<DdsSecurity>& security) {
  if (!security) return "off";
  const std::string who = security->identity.empty() ? "(no identity)" : security->identity;
  return "identity " + who + " from " + security->keystore + " (from " + security->source + ")";
}

}  // namespace duo::app
