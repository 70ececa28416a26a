#pragma once
// DDS Security on a participant (docs/security.md): the identity of the process's setting
// (app::dds_security()), checked before Fast DDS sees it, and Fast DDS's builtin plugins
// (PKI-DH authentication, signed governance and permissions, AES-GCM) on the participant's QoS
// (private to the middleware).

#include <fastdds/dds/domain/qos/DomainParticipantQos.hpp>
#include <string>

namespace duo::services {

//! Sets the security properties on `qos` (the participant of `node` on `domain`), after
//! checking the identity's files (security::check_identity). Off: logs once, as a warning,
//! that anyone on the domain can command the robots. Whatever `dds.sec.*` properties an XML
//! profile set are dropped: the keystore alone says whether security is on. Throws
//! std::invalid_argument with one line naming what is wrong: no identity, an identity that
//! does not check, or a Discovery Server profile (Fast DDS 2.9 cannot secure one).
void apply_dds_security(eprosima::fastdds::dds::DomainParticipantQos& qos, const std::string& node,
                        int domain);

//! Whether the participant of the last apply_dds_security runs secured.
bool dds_security_on();

//! When a writer (`publish`) or reader on `dds_topic` could not be created and security is
//! on: why the identity may not (security::permission_problem), as one line; "" when its
//! permissions allow it (the failure is something else) or security is off.
std::string endpoint_refusal(const std::string& dds_topic, bool publish);

}  // namespace duo::services
