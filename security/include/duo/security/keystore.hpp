#pragma once
// A DDS Security keystore (docs/security.md), made with OpenSSL's library:
//   KS/public/{identity_ca.cert.pem, permissions_ca.cert.pem, identity_ca.crl.pem}
//   KS/private/{identity_ca.key.pem, permissions_ca.key.pem}       (0700; keys 0600)
//   KS/enclaves/governance.{xml,p7s}
//   KS/enclaves/NAME/{identity_ca.cert.pem, cert.pem, key.pem, permissions_ca.cert.pem,
//                     governance.p7s, permissions.xml, permissions.p7s, identity_ca.crl.pem}
// Two CAs: the identity CA issues the participants' certificates; the permissions CA only signs
// the governance and the permissions (Fast DDS 2.9.1 would accept a document signed by any
// certificate its CA issued: with one CA, every identity could grant itself everything).
// An enclave holds copies, not links: one directory is what goes to a machine.

#include <chrono>
#include <filesystem>
#include <optional>
#include <string>
#include <string_view>

#include "duo/security/roles.hpp"

namespace duo::security {

//! The files of one identity, as Fast DDS's properties name them.
struct EnclaveFiles {
  std::filesystem::path dir, identity_ca, certificate, private_key, permissions_ca, governance,
      permissions, crl /* may not exist */;
};
//! KS/enclaves/NAME/{identity_ca.cert.pem, cert.pem, key.pem, permissions_ca.cert.pem,
//! governance.p7s, permissions.p7s, identity_ca.crl.pem}
EnclaveFiles enclave_files(const std::filesystem::path& keystore, std::string_view identity);
//! The same files in an enclave directory of its own (/etc/duo/keystore/enclaves/NAME).
EnclaveFiles enclave_files_in(const std::filesystem::path& enclave_dir);

struct IdentityOptions {
  std::string role;  // "" = the name itself must be a standard identity
  std::optional<std::chrono::system_clock::time_point> not_after;  // default now + 10 years
  bool replace{false};  // an existing identity: revoke its certificate and issue a new one
  //! Instead of a role's, this grant as it is (a benchmark's or a test rig's own topics).
  std::optional<Grant> grant{};
};

//! Makes the two CAs, the CRL, the governance and every standard identity in `dir`. Refuses
//! (std::invalid_argument) an existing non-empty `dir`; other failures: std::runtime_error.
void create_keystore(const std::filesystem::path& dir);

//! Issues identity `name` (a new key, certificate and signed permissions) in KS/enclaves/NAME.
//! Needs the keystore's private CA keys. Refuses (std::invalid_argument) a bad name, an unknown
//! role, an existing identity without `replace`, a not_after past the identity CA's own expiry.
//! With `replace`, the old certificate is revoked in public/identity_ca.crl.pem, and the new
//! CRL is copied into every enclave of the keystore.
void create_identity(const std::filesystem::path& keystore, std::string_view name,
                     const IdentityOptions& options);

//! "2027-01-31" (midnight UTC) or "2027-01-31T12:00:00Z" (UTC); nullopt for anything else.
std::optional<std::chrono::system_clock::time_point> parse_utc_time(std::string_view text);
//! "2027-01-31 12:00:00 UTC".
std::string format_utc_time(std::chrono::system_clock::time_point t);

}  // namespace duo::security
