#pragma once
// The pre-flight every program runs on its identity before Fast DDS sees the files: Fast DDS
// then checks the same again, but says little (an empty error, or a warning below its default
// verbosity), so this is where the one clear line comes from.

#include <chrono>
#include <string>
#include <string_view>
#include <vector>

#include "duo/security/keystore.hpp"

namespace duo::security {

//! Throws std::invalid_argument with ONE line naming the identity, the file and what is wrong:
//! a missing file, key.pem readable by others, cert.pem not issued by identity_ca.cert.pem,
//! expired or not yet valid (with the date), revoked by identity_ca.crl.pem, the key not the
//! certificate's, governance or permissions not signed by the permissions CA itself (only it may
//! sign: stricter than Fast DDS 2.9.1, see keystore.hpp), no grant for CN=<identity>, the grant
//! outside its validity.
void check_identity(const EnclaveFiles& files, std::string_view identity);

//! What check_identity found, for `duo security check`.
struct IdentitySummary {
  std::string subject;  // "CN=controller-left"
  std::chrono::system_clock::time_point not_after;
  std::vector<std::string> publish, subscribe;  // the grant's allowed topics (patterns)
};
//! check_identity, then what it read.
IdentitySummary check_identity_summary(const EnclaveFiles& files, std::string_view identity);

//! "" when the identity's signed permissions let it publish (or subscribe) `dds_topic`, under
//! Fast DDS 2.9.1's rules: the first governance rule matching the topic says whether access is
//! controlled; then the first rule of the grant, in document order, that lists a matching topic
//! decides (fnmatch without FNM_PATHNAME). Else why not, one phrase. Unreadable or unsigned
//! documents are a reason too.
std::string permission_problem(const EnclaveFiles& files, std::string_view identity,
                               const std::string& dds_topic, bool publish);

}  // namespace duo::security
