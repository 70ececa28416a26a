// The keystore (security/src/keystore.cpp): its layout and file modes, and OpenSSL's own
// command line agreeing with what it wrote.
#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <sys/stat.h>

#include <algorithm>
#include <chrono>
#include <filesystem>

#include "duo/security/identity_check.hpp"
#include "duo/security/keystore.hpp"
#include "duo/security/properties.hpp"
#include "duo/security/roles.hpp"
#include "scratch.hpp"

namespace {

namespace fs = std::filesystem;
namespace sec = duo::security;
using duo::test::mode_of;
using duo::test::openssl;
using duo::test::read_file;
using duo::test::Scratch;
using testing::HasSubstr;

class Keystore : public testing::Test {
 protected:
  static void SetUpTestSuite() {
    scratch_ = new Scratch;
    ks_ = scratch_->path() / "ks";
    sec::create_keystore(ks_);
  }
  static void TearDownTestSuite() { delete scratch_; }
  static std::string p(const std::string& rel) { return (ks_ / rel).string(); }

  static inline Scratch* scratch_{nullptr};
  static inline fs::path ks_;
};

TEST_F(Keystore, LayoutAndModes) {
  EXPECT_EQ(mode_of(ks_ / "private"), 0700u);
  for (const auto* key : {"private/identity_ca.key.pem", "private/permissions_ca.key.pem"}) {
    EXPECT_EQ(mode_of(ks_ / key), 0600u) << key;
  }
  for (const auto* f :
       {"public/identity_ca.cert.pem", "public/permissions_ca.cert.pem",
        "public/identity_ca.crl.pem", "enclaves/governance.xml", "enclaves/governance.p7s"}) {
    EXPECT_TRUE(fs::is_regular_file(ks_ / f)) << f;
    EXPECT_EQ(mode_of(ks_ / f), 0644u) << f;
  }
  for (const auto& id : sec::standard_identities()) {
    const auto files = sec::enclave_files(ks_, id);
    for (const auto& f :
         {files.identity_ca, files.certificate, files.private_key, files.permissions_ca,
          files.governance, files.permissions, files.crl, files.dir / "permissions.xml"}) {
      EXPECT_TRUE(fs::is_regular_file(fs::symlink_status(f))) << f << ": a copy, not a link";
    }
    EXPECT_EQ(mode_of(files.private_key), 0600u) << id;
    EXPECT_EQ(mode_of(files.certificate), 0644u) << id;
    EXPECT_EQ(read_file(files.identity_ca), read_file(ks_ / "public/identity_ca.cert.pem"));
    EXPECT_EQ(read_file(files.governance), read_file(ks_ / "enclaves/governance.p7s"));
    EXPECT_NO_THROW(sec::check_identity(files, id)) << id;
  }
  EXPECT_FALSE(fs::exists(ks_ / "enclaves/.planner.new"));  // no staging left behind
}

TEST_F(Keystore, KeysAreNeverWrittenReadableEvenUnderAPermissiveUmask) {
  Scratch s;
  const auto old = ::umask(0);
  sec::create_keystore(s / "ks");
  ::umask(old);
  EXPECT_EQ(mode_of(s / "ks/private/identity_ca.key.pem"), 0600u);
  EXPECT_EQ(mode_of(s / "ks/enclaves/monitor/key.pem"), 0600u);
  EXPECT_EQ(mode_of(s / "ks/private"), 0700u);
}

TEST_F(Keystore, OpensslVerifiesTheCertificatesAgainstTheIdentityCaAndItsCrl) {
  const auto r =
      openssl({"verify", "-crl_check", "-CRLfile", p("public/identity_ca.crl.pem"), "-CAfile",
               p("public/identity_ca.cert.pem"), p("enclaves/controller-left/cert.pem")});
  EXPECT_EQ(r.exit_code, 0) << r.output;
  EXPECT_THAT(r.output, HasSubstr(": OK"));
  // The permissions CA vouches for no certificate.
  const auto other = openssl({"verify", "-CAfile", p("public/permissions_ca.cert.pem"),
                              p("enclaves/controller-left/cert.pem")});
  EXPECT_NE(other.exit_code, 0) << other.output;
}

TEST_F(Keystore, CertificatesAreV3P256Sha256WithTheSubjectFastDdsCompares) {
  const auto subject = openssl({"x509", "-in", p("enclaves/controller-left/cert.pem"), "-noout",
                                "-subject", "-nameopt", "RFC2253"});
  EXPECT_EQ(subject.output, "subject=CN=controller-left\n");
  const auto text =
      openssl({"x509", "-in", p("enclaves/controller-left/cert.pem"), "-noout", "-text"});
  EXPECT_THAT(text.output, HasSubstr("Version: 3 (0x2)"));
  EXPECT_THAT(text.output, HasSubstr("ASN1 OID: prime256v1"));
  EXPECT_THAT(text.output, HasSubstr("Signature Algorithm: ecdsa-with-SHA256"));
  EXPECT_THAT(text.output, HasSubstr("CA:FALSE"));
  EXPECT_THAT(text.output, HasSubstr("Issuer: CN = TetherDuo identity CA"));
  const auto ca = openssl({"x509", "-in", p("public/permissions_ca.cert.pem"), "-noout", "-ext",
                           "keyUsage,basicConstraints"});
  EXPECT_THAT(ca.output, HasSubstr("Digital Signature"));
  EXPECT_THAT(ca.output, testing::Not(HasSubstr("Certificate Sign")));
  EXPECT_THAT(ca.output, HasSubstr("CA:TRUE"));
  const auto id_ca =
      openssl({"x509", "-in", p("public/identity_ca.cert.pem"), "-noout", "-ext", "keyUsage"});
  EXPECT_THAT(id_ca.output, HasSubstr("Certificate Sign, CRL Sign"));
}

TEST_F(Keystore, OpensslVerifiesTheSignedDocumentsAsFastDdsDoes) {
  for (const auto& [p7s, xml] :
       {std::pair{"enclaves/governance.p7s", "enclaves/governance.xml"},
        std::pair{"enclaves/monitor/permissions.p7s", "enclaves/monitor/permissions.xml"}}) {
    // -text: Fast DDS verifies with PKCS7_TEXT, which needs the text/plain part.
    const auto r = openssl({"smime", "-verify", "-text", "-CAfile",
                            p("public/permissions_ca.cert.pem"), "-in", p(p7s)});
    EXPECT_EQ(r.exit_code, 0) << r.output;
    EXPECT_THAT(r.output, HasSubstr("Verification successful"));
    // The signed text is canonical S/MIME: CRLF line ends (tinyxml2 reads them as LF).
    auto text = r.output;
    text.erase(std::remove(text.begin(), text.end(), '\r'), text.end());
    EXPECT_THAT(text, HasSubstr(read_file(ks_ / xml)));
    const auto nointern = openssl({"smime", "-verify", "-text", "-nointern", "-certfile",
                                   p("public/permissions_ca.cert.pem"), "-CAfile",
                                   p("public/permissions_ca.cert.pem"), "-in", p(p7s)});
    EXPECT_EQ(nointern.exit_code, 0) << nointern.output;
  }
  EXPECT_THAT(
      read_file(ks_ / "enclaves/governance.p7s"),
      HasSubstr("Content-Type: multipart/signed; protocol=\"application/x-pkcs7-signature\""));
}

TEST_F(Keystore, ThePermissionsValidityIsTheCertificates) {
  const auto dates = openssl({"x509", "-in", p("enclaves/planner/cert.pem"), "-noout", "-startdate",
                              "-enddate", "-dateopt", "iso_8601"});
  ASSERT_EQ(dates.exit_code, 0) << dates.output;
  // notBefore=2026-12-23 08:00:00Z -> <not_before>2026-12-23T08:00:00</not_before>
  const auto xml = read_file(ks_ / "enclaves/planner/permissions.xml");
  for (const auto* field : {"notBefore=", "notAfter="}) {
    const auto at = dates.output.find(field);
    ASSERT_NE(at, std::string::npos) << dates.output;
    std::string when = dates.output.substr(at + std::string(field).size(), 19);
    when[10] = 'T';
    EXPECT_THAT(xml, HasSubstr(">" + when + "<")) << field;
  }
  EXPECT_THAT(xml, HasSubstr("<subject_name>CN=planner</subject_name>"));
  EXPECT_THAT(xml, HasSubstr("<default>DENY</default>"));
  EXPECT_THAT(xml, HasSubstr("<id_range><min>0</min><max>232</max></id_range>"));
}

TEST_F(Keystore, TheGovernanceRulesInOrder) {
  const auto xml = read_file(ks_ / "enclaves/governance.xml");
  std::vector<std::size_t> at;
  for (const auto* rule : {"rt/duo/*", "rq/duo/*", "rr/duo/*", "ros_discovery_info", "*"}) {
    at.push_back(xml.find("<topic_expression>" + std::string(rule) + "</topic_expression>"));
    EXPECT_NE(at.back(), std::string::npos) << rule;
  }
  EXPECT_TRUE(std::is_sorted(at.begin(), at.end()));
  EXPECT_THAT(xml, HasSubstr("<allow_unauthenticated_participants>false<"));
  EXPECT_THAT(xml, HasSubstr("<enable_join_access_control>true<"));
  EXPECT_THAT(xml, HasSubstr("<rtps_protection_kind>NONE<"));
  EXPECT_THAT(xml, testing::Not(HasSubstr("access_control>false<")));
}

TEST(KeystoreCreation, RefusesADirectoryThatIsNotEmpty) {
  Scratch s;
  duo::test::write_file(s / "something", "x");
  EXPECT_THROW(sec::create_keystore(s.path()), std::invalid_argument);
  EXPECT_FALSE(fs::exists(s / "private"));
  fs::create_directory(s / "empty");
  EXPECT_NO_THROW(sec::create_keystore(s / "empty"));
}

std::string refusal(const fs::path& ks, const std::string& name, const sec::IdentityOptions& o) {
  try {
    sec::create_identity(ks, name, o);
  } catch (const std::invalid_argument& e) {
    return e.what();
  }
  return "";
}

TEST(KeystoreCreation, CreateIdentityRefusesWhatItCannotDo) {
  Scratch s;
  const auto ks = s / "ks";
  sec::create_keystore(ks);
  EXPECT_THAT(refusal(ks, "planner", {}), HasSubstr("identity planner exists"));
  EXPECT_THAT(refusal(ks, "Planner", {}), HasSubstr("a-z"));
  EXPECT_THAT(refusal(ks, "spare", {}), HasSubstr("'spare' is not a standard identity"));
  EXPECT_THAT(refusal(ks, "spare", {"pilot", {}, false}), HasSubstr("unknown role 'pilot'"));
  EXPECT_THAT(
      refusal(ks, "spare",
              {"monitor", std::chrono::system_clock::now() + std::chrono::days(40 * 365), false}),
      HasSubstr("would outlive the identity CA"));
  EXPECT_FALSE(fs::exists(ks / "enclaves/spare"));
  // A copy of the enclaves and public/ alone (a robot's) cannot issue identities.
  const auto copy = s / "copy";
  fs::create_directories(copy);
  fs::copy(ks / "public", copy / "public", fs::copy_options::recursive);
  fs::copy(ks / "enclaves", copy / "enclaves", fs::copy_options::recursive);
  EXPECT_THAT(
      refusal(copy, "spare", {"monitor", {}, false}),
      HasSubstr("identity_ca.key.pem is missing: identities are made where the CA keys are"));
  EXPECT_THAT(refusal(s / "nothing", "spare", {"monitor", {}, false}), HasSubstr("not a keystore"));
}

TEST(KeystoreCreation, AnIdentityWithTheGrantOfARole) {
  Scratch s;
  const auto ks = s / "ks";
  sec::create_keystore(ks);
  sec::create_identity(ks, "laptop-2", {"monitor", {}, false});
  const auto summary = sec::check_identity_summary(sec::enclave_files(ks, "laptop-2"), "laptop-2");
  EXPECT_EQ(summary.subject, "CN=laptop-2");
  EXPECT_EQ(summary.publish, sec::standard_grant("monitor")->publish);
  EXPECT_EQ(summary.subscribe, sec::standard_grant("monitor")->subscribe);
}

TEST(KeystoreCreation, ReplacingAnIdentityRevokesItsOldCertificateEverywhere) {
  Scratch s;
  const auto ks = s / "ks";
  sec::create_keystore(ks);
  const auto old_cert = s / "old-cert.pem";
  fs::copy_file(ks / "enclaves/bridge-left/cert.pem", old_cert);
  const auto crl_before = read_file(ks / "public/identity_ca.crl.pem");
  sec::create_identity(ks, "bridge-left", {"", {}, true});
  EXPECT_NE(read_file(ks / "enclaves/bridge-left/cert.pem"), read_file(old_cert));
  const auto crl = read_file(ks / "public/identity_ca.crl.pem");
  EXPECT_NE(crl, crl_before);
  for (const auto& id : sec::standard_identities()) {
    EXPECT_EQ(read_file(sec::enclave_files(ks, id).crl), crl) << id << " has the new CRL";
    EXPECT_NO_THROW(sec::check_identity(sec::enclave_files(ks, id), id)) << id;
  }
  const auto revoked =
      openssl({"verify", "-crl_check", "-CRLfile", (ks / "public/identity_ca.crl.pem").string(),
               "-CAfile", (ks / "public/identity_ca.cert.pem").string(), old_cert.string()});
  EXPECT_NE(revoked.exit_code, 0);
  EXPECT_THAT(revoked.output, HasSubstr("certificate revoked"));
  // A machine still holding the old identity, given the new CRL: refused.
  const auto files = sec::enclave_files(ks, "bridge-left");
  fs::copy_file(old_cert, files.certificate, fs::copy_options::overwrite_existing);
  try {
    sec::check_identity(files, "bridge-left");
    ADD_FAILURE() << "a revoked certificate passed";
  } catch (const std::invalid_argument& e) {
    EXPECT_THAT(e.what(),
                HasSubstr("identity bridge-left: cert.pem is revoked (identity_ca.crl.pem)"));
  }
  // A second rotation keeps the first revocation.
  sec::create_identity(ks, "bridge-left", {"", {}, true});
  const auto still =
      openssl({"verify", "-crl_check", "-CRLfile", (ks / "public/identity_ca.crl.pem").string(),
               "-CAfile", (ks / "public/identity_ca.cert.pem").string(), old_cert.string()});
  EXPECT_THAT(still.output, HasSubstr("certificate revoked"));
}

TEST(KeystoreTimes, ParseUtcTime) {
  using std::chrono::system_clock;
  EXPECT_EQ(sec::parse_utc_time("2027-01-31"), system_clock::from_time_t(1801353600));
  EXPECT_EQ(sec::parse_utc_time("2027-01-31T12:00:01Z"), system_clock::from_time_t(1801396801));
  EXPECT_FALSE(sec::parse_utc_time("2027-02-31"));
  EXPECT_FALSE(sec::parse_utc_time("2027-01-31T12:00:01"));  // no zone: ambiguous
  EXPECT_FALSE(sec::parse_utc_time("2027-01-31 12:00:01Z"));
  EXPECT_FALSE(sec::parse_utc_time("tomorrow"));
  EXPECT_FALSE(sec::parse_utc_time(""));
  EXPECT_EQ(sec::format_utc_time(system_clock::from_time_t(1801396801)), "2027-01-31 12:00:01 UTC");
}

TEST(KeystoreProperties, EveryPluginAndTheCrlOnlyWhenThereIsOne) {
  Scratch s;
  sec::create_keystore(s / "ks");
  const auto f = sec::enclave_files(s / "ks", "planner");
  const auto props = sec::participant_properties(f);
  const auto value = [&](const std::string& name) {
    for (const auto& [n, v] : props) {
      if (n == name) return v;
    }
    return std::string("(absent)");
  };
  EXPECT_EQ(value("dds.sec.auth.plugin"), "builtin.PKI-DH");
  EXPECT_EQ(value("dds.sec.access.plugin"), "builtin.Access-Permissions");
  EXPECT_EQ(value("dds.sec.crypto.plugin"), "builtin.AES-GCM-GMAC");
  EXPECT_EQ(value("dds.sec.auth.builtin.PKI-DH.private_key"), "file://" + f.private_key.string());
  EXPECT_EQ(value("dds.sec.auth.builtin.PKI-DH.identity_crl"), "file://" + f.crl.string());
  EXPECT_EQ(value("dds.sec.access.builtin.Access-Permissions.governance"),
            "file://" + f.governance.string());
  for (const auto& [n, v] : props) {
    if (v.rfind("file://", 0) == 0) {
      EXPECT_EQ(v.rfind("file:///", 0), 0u) << n << ": absolute";
    }
  }
  fs::remove(f.crl);
  EXPECT_EQ(sec::participant_properties(f).size(), props.size() - 1);
}

}  // namespace
