#pragma once
// The keystore's XML documents and their S/MIME signatures (what Fast DDS's access control
// plugin reads), public for the tests that forge or tamper with them.

#include <chrono>
#include <filesystem>
#include <string>
#include <string_view>

#include "duo/security/roles.hpp"

namespace duo::security {

//! The governance of every TetherDuo domain (0..232): authenticated participants only, join
//! access control, discovery and liveliness encrypted; rt/duo/*, rq/duo/*, rr/duo/* encrypted,
//! ros_discovery_info signed, then a catch-all `*` encrypted; read and write access control on
//! everywhere.
std::string governance_xml();

//! One grant for CN=<identity>, valid from `not_before` to `not_after` (written as UTC without
//! a zone), on domains 0..232, default DENY.
std::string permissions_xml(std::string_view identity, const Grant& grant,
                            std::chrono::system_clock::time_point not_before,
                            std::chrono::system_clock::time_point not_after);

//! `text` signed as S/MIME multipart/signed with a text/plain part (PKCS7_DETACHED | PKCS7_TEXT,
//! what Fast DDS verifies with PKCS7_TEXT), by the certificate and key in these PEM files.
//! Throws std::runtime_error.
std::string sign_document(const std::string& text, const std::filesystem::path& signer_certificate,
                          const std::filesystem::path& signer_key);

//! The text of signed document `p7s` when `ca` itself signed it (PKCS7_NOINTERN: a certificate
//! `ca` issued, or one carried in the document, is not enough). Throws std::invalid_argument
//! "<file> <what is wrong>" (without the identity).
std::string verified_document(const std::filesystem::path& p7s, const std::filesystem::path& ca);

}  // namespace duo::security
