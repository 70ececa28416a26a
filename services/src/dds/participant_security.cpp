#include "participant_security.hpp"

#include <algorithm>
#include <atomic>
#include <filesystem>
#include <mutex>
#include <stdexcept>

#include "duo/common/dds_security.hpp"
#include "duo/common/log.hpp"
#include "duo/security/identity_check.hpp"
#include "duo/security/keystore.hpp"
#include "duo/security/properties.hpp"
#include "duo/security/roles.hpp"
#include "security_log.hpp"

namespace duo::services {

namespace dds = eprosima::fastdds::dds;
namespace rtps = eprosima::fastrtps::rtps;

namespace {

std::once_flag g_off_said;
std::once_flag g_on_said;
std::atomic<bool> g_on{false};

bool is_security_property(const rtps::Property& p) { return p.name().rfind("dds.sec.", 0) == 0; }

// The keystore's identity folder, as absolute paths: Fast DDS resolves a relative file:// URI
// against the working directory, which a unit does not choose.
security::EnclaveFiles enclave_of(const app::DdsSecurity& s) {
  std::error_code ec;
  const auto keystore = std::filesystem::absolute(s.keystore, ec);
  return security::enclave_files(ec ? std::filesystem::path(s.keystore) : keystore, s.identity);
}

}  // namespace

void apply_dds_security(dds::DomainParticipantQos& qos, const std::string& node, int domain) {
  auto& props = qos.properties().properties();
  const bool from_xml = std::any_of(props.begin(), props.end(), is_security_property);
  props.erase(std::remove_if(props.begin(), props.end(), is_security_property), props.end());
  if (from_xml) {
    log::get("dds")->warn(
        "the DDS profile's dds.sec.* properties are ignored: --security or DUO_SECURITY says "
        "whether security is on (docs/security.md)");
  }
  const auto security = app::dds_security();
  g_on = false;  // until this participant's identity has checked
  if (!security) {
    std::call_once(g_off_said, [&] {
      log::get("dds")->warn(
          "DDS Security is OFF: any program on domain {} can command the robots (--security "
          "KEYSTORE or DUO_SECURITY turns it on, docs/security.md)",
          domain);
    });
    return;
  }
  const std::string what = "--security " + security->keystore + " (from " + security->source + ")";
  if (security->identity.empty()) {
    throw std::invalid_argument(what + ": " + node +
                                " has no role of its own; name its identity with --identity NAME");
  }
  if (const auto problem = security::identity_problem(security->identity); !problem.empty()) {
    throw std::invalid_argument(what + ": identity '" + security->identity + "': " + problem);
  }
  using DP = rtps::DiscoveryProtocol_t;
  const auto protocol = qos.wire_protocol().builtin.discovery_config.discoveryProtocol;
  if (protocol != DP::SIMPLE && protocol != DP::NONE) {
    // PDPClient/PDPServer never run the authentication handshake in 2.9 (it came in 2.10).
    throw std::invalid_argument(
        what +
        ": the DDS profile uses a Discovery Server, which Fast DDS 2.9 cannot secure; "
        "use simple discovery (/etc/duo/dds/lan.xml)");
  }
  const security::EnclaveFiles files = enclave_of(*security);
  security::check_identity(files, security->identity);  // one line naming the file, or throws

  for (auto& [name, value] : security::participant_properties(files)) {
    props.emplace_back(std::move(name), std::move(value));
  }
  // No dds.sec.log.* property: Fast DDS's logging plugin would take the plugins' errors away
  // from its Log, where SecurityLog reads the refusals of remote participants.
  SecurityLog::install();
  g_on = true;
  std::call_once(g_on_said, [&] {
    log::get("dds")->info("DDS Security on: identity {} ({})", security->identity,
                          files.dir.string());
  });
}

bool dds_security_on() { return g_on.load(); }

std::string endpoint_refusal(const std::string& dds_topic, bool publish) {
  const auto security = app::dds_security();
  if (!g_on || !security) return "";
  const security::EnclaveFiles files = enclave_of(*security);
  const std::string why =
      security::permission_problem(files, security->identity, dds_topic, publish);
  if (why.empty()) return "";
  return "identity " + security->identity + " may not " + (publish ? "publish " : "subscribe to ") +
         dds_topic + ": " + why + " (" + files.permissions.string() + ")";
}

}  // namespace duo::services
