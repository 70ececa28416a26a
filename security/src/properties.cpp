#include "duo/security/properties.hpp"

#include <filesystem>

namespace duo::security {

std::vector<std::pair<std::string, std::string>> participant_properties(const EnclaveFiles& f) {
  namespace fs = std::filesystem;
  const auto uri = [](const fs::path& p) { return "file://" + fs::absolute(p).string(); };
  const std::string auth = "dds.sec.auth.builtin.PKI-DH.";
  const std::string access = "dds.sec.access.builtin.Access-Permissions.";
  std::vector<std::pair<std::string, std::string>> p{
      {"dds.sec.auth.plugin", "builtin.PKI-DH"},
      {auth + "identity_ca", uri(f.identity_ca)},
      {auth + "identity_certificate", uri(f.certificate)},
      {auth + "private_key", uri(f.private_key)},
  };
  std::error_code ec;
  if (fs::exists(f.crl, ec)) p.emplace_back(auth + "identity_crl", uri(f.crl));
  p.emplace_back("dds.sec.access.plugin", "builtin.Access-Permissions");
  p.emplace_back(access + "permissions_ca", uri(f.permissions_ca));
  p.emplace_back(access + "governance", uri(f.governance));
  p.emplace_back(access + "permissions", uri(f.permissions));
  p.emplace_back("dds.sec.crypto.plugin", "builtin.AES-GCM-GMAC");
  return p;
}

}  // namespace duo::security
