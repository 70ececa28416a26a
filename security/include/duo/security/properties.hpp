#pragma once
// The participant properties that give a Fast DDS participant an identity, as strings (this
// library stays DDS-free): what every program puts in its DomainParticipantQos.

#include <string>
#include <utility>
#include <vector>

#include "duo/security/keystore.hpp"

namespace duo::security {

//! (name, value) pairs for Fast DDS 2.9.1's builtin plugins: PKI-DH authentication (with
//! identity_crl when the enclave has identity_ca.crl.pem: 2.9.1 then checks every certificate,
//! its own and its peers', against it), Access-Permissions and AES-GCM-GMAC. The files as
//! absolute file:// URIs (Fast DDS takes the rest of the URI as a path, relative to the working
//! directory otherwise). Without dds.sec.auth.plugin Fast DDS silently runs unsecured: set them
//! all, in code, never from an XML profile.
std::vector<std::pair<std::string, std::string>> participant_properties(const EnclaveFiles& files);

}  // namespace duo::security
