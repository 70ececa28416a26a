#include "duo/security/documents.hpp"

#include <openssl/err.h>
#include <openssl/pem.h>

#include <ctime>
#include <stdexcept>

#include "duo/common/input.hpp"
#include "ssl.hpp"
#include "xml.hpp"

namespace duo::security {
namespace {

using namespace detail;

constexpr const char* kDomains =
    "<domains><id_range><min>0</min><max>232</max></id_range></domains>";

std::string topic_rule(const std::string& expression, const std::string& protection,
                       bool liveliness) {
  const std::string live = liveliness ? "true" : "false";
  return "      <topic_rule>\n"
         "        <topic_expression>" +
         expression +
         "</topic_expression>\n"
         "        <enable_discovery_protection>true</enable_discovery_protection>\n"
         "        <enable_liveliness_protection>" +
         live +
         "</enable_liveliness_protection>\n"
         "        <enable_read_access_control>true</enable_read_access_control>\n"
         "        <enable_write_access_control>true</enable_write_access_control>\n"
         "        <metadata_protection_kind>" +
         protection +
         "</metadata_protection_kind>\n"
         "        <data_protection_kind>" +
         protection +
         "</data_protection_kind>\n"
         "      </topic_rule>\n";
}

//! Permissions' validity: UTC, without a zone (Fast DDS ignores one anyway).
std::string grant_time_text(std::chrono::system_clock::time_point t) {
  const std::time_t s = std::chrono::system_clock::to_time_t(t);
  std::tm tm{};
  gmtime_r(&s, &tm);
  char out[32];
  std::strftime(out, sizeof out, "%Y-%m-%dT%H:%M:%S", &tm);
  return out;
}

std::string topics(const std::vector<std::string>& list) {
  std::string out = "          <topics>\n";
  for (const auto& t : list) out += "            <topic>" + xml_escape(t) + "</topic>\n";
  return out + "          </topics>\n";
}

}  // namespace

std::string governance_xml() {
  // Rules in order, the first matching decides: what commands or localises a robot and our
  // services encrypted; the graph signed (every identity reads and writes it); the catch-all
  // last, since a topic no rule covers cannot have a writer or reader at all.
  return std::string(
             "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n"
             "<dds xmlns:xsi=\"http://www.w3.org/2001/XMLSchema-instance\" "
             "xsi:noNamespaceSchemaLocation=\"http://www.omg.org/spec/DDS-SECURITY/20170901/"
             "omg_shared_ca_governance.xsd\">\n"
             "  <domain_access_rules>\n"
             "    <domain_rule>\n"
             "      ") +
         kDomains +
         "\n"
         "      <allow_unauthenticated_participants>false</allow_unauthenticated_participants>\n"
         "      <enable_join_access_control>true</enable_join_access_control>\n"
         "      <discovery_protection_kind>ENCRYPT</discovery_protection_kind>\n"
         "      <liveliness_protection_kind>ENCRYPT</liveliness_protection_kind>\n"
         "      <rtps_protection_kind>NONE</rtps_protection_kind>\n"
         "      <topic_access_rules>\n" +
         topic_rule("rt/duo/*", "ENCRYPT", true) + topic_rule("rq/duo/*", "ENCRYPT", true) +
         topic_rule("rr/duo/*", "ENCRYPT", true) + topic_rule("ros_discovery_info", "SIGN", false) +
         topic_rule("*", "ENCRYPT", true) +
         "      </topic_access_rules>\n"
         "    </domain_rule>\n"
         "  </domain_access_rules>\n"
         "</dds>\n";
}

std::string permissions_xml(std::string_view identity, const Grant& grant,
                            std::chrono::system_clock::time_point not_before,
                            std::chrono::system_clock::time_point not_after) {
  const auto name = xml_escape(identity);
  return "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n"
         "<dds xmlns:xsi=\"http://www.w3.org/2001/XMLSchema-instance\" "
         "xsi:noNamespaceSchemaLocation=\"http://www.omg.org/spec/DDS-SECURITY/20170901/"
         "omg_shared_ca_permissions.xsd\">\n"
         "  <permissions>\n"
         "    <grant name=\"" +
         name +
         "\">\n"
         "      <subject_name>CN=" +
         name +
         "</subject_name>\n"
         "      <validity>\n"
         "        <not_before>" +
         grant_time_text(not_before) +
         "</not_before>\n"
         "        <not_after>" +
         grant_time_text(not_after) +
         "</not_after>\n"
         "      </validity>\n"
         "      <allow_rule>\n"
         "        " +
         kDomains +
         "\n"
         "        <publish>\n" +
         topics(grant.publish) +
         "        </publish>\n"
         "        <subscribe>\n" +
         topics(grant.subscribe) +
         "        </subscribe>\n"
         "      </allow_rule>\n"
         "      <default>DENY</default>\n"
         "    </grant>\n"
         "  </permissions>\n"
         "</dds>\n";
}

std::string sign_document(const std::string& text, const std::filesystem::path& signer_certificate,
                          const std::filesystem::path& signer_key) {
  const auto cert = load_certificate(signer_certificate);
  const auto key = load_private_key(signer_key);
  const int flags = PKCS7_DETACHED | PKCS7_TEXT;  // SROS2's; Fast DDS verifies with PKCS7_TEXT
  Bio in(BIO_new_mem_buf(text.data(), static_cast<int>(text.size())));
  Pkcs7 p7(PKCS7_sign(cert.get(), key.get(), nullptr, in.get(), flags));
  if (!p7) throw std::runtime_error("cannot sign: " + openssl_error());
  Bio again(BIO_new_mem_buf(text.data(), static_cast<int>(text.size())));  // sign consumed `in`
  Bio out(BIO_new(BIO_s_mem()));
  if (SMIME_write_PKCS7(out.get(), p7.get(), again.get(), flags) != 1) {
    throw std::runtime_error("cannot write S/MIME: " + openssl_error());
  }
  char* data = nullptr;
  const long n = BIO_get_mem_data(out.get(), &data);
  return std::string(data, static_cast<std::size_t>(n));
}

std::string verified_document(const std::filesystem::path& p7s, const std::filesystem::path& ca) {
  const auto name = input::printable_path(p7s.filename());
  const auto ca_name = input::printable_path(ca.filename());
  const auto ca_cert = load_certificate(ca);
  const auto text = read_text(p7s);
  Bio in(BIO_new_mem_buf(text.data(), static_cast<int>(text.size())));
  BIO* content_raw = nullptr;
  Pkcs7 p7(SMIME_read_PKCS7(in.get(), &content_raw));
  Bio content(content_raw);
  if (!p7 || !content) {
    ERR_clear_error();
    throw std::invalid_argument(name + " is not an S/MIME signed document");
  }
  Store store(X509_STORE_new());
  X509_STORE_add_cert(store.get(), ca_cert.get());
  Certificates signers(sk_X509_new_null());
  sk_X509_push(signers.get(), X509_dup(ca_cert.get()));
  Bio out(BIO_new(BIO_s_mem()));
  // NOINTERN: the signer must be `ca` itself, not any certificate the document carries (Fast
  // DDS 2.9.1 accepts those when the store verifies them: with one CA, any identity's key).
  const int ok = PKCS7_verify(p7.get(), signers.get(), store.get(), content.get(), out.get(),
                              PKCS7_TEXT | PKCS7_NOINTERN);
  if (ok != 1) {
    const unsigned long e = ERR_peek_error();
    const int reason = ERR_GET_REASON(e);
    std::string why = openssl_error();
    if (reason == PKCS7_R_SIGNER_CERTIFICATE_NOT_FOUND) {
      why = "is signed by another key than the permissions CA's (" + ca_name + ")";
    } else if (reason == PKCS7_R_DIGEST_FAILURE || reason == PKCS7_R_SIGNATURE_FAILURE) {
      why = "was changed after it was signed (its signature does not match its text)";
    } else if (reason == PKCS7_R_NO_CONTENT || reason == PKCS7_R_NO_SIGNATURES_ON_DATA) {
      why = "holds no signed text";
    } else {
      why = "does not verify against " + ca_name + " (" + why + ")";
    }
    throw std::invalid_argument(name + " " + why);
  }
  char* data = nullptr;
  const long n = BIO_get_mem_data(out.get(), &data);
  return std::string(data, static_cast<std::size_t>(n));
}

}  // namespace duo::security
