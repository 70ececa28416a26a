// check_identity (security/src/identity_check.cpp): every broken identity refused, each with
// its own one line naming the identity and the file.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <chrono>
#include <filesystem>

#include "duo/security/documents.hpp"
#include "duo/security/identity_check.hpp"
#include "duo/security/keystore.hpp"
#include "duo/security/roles.hpp"
#include "scratch.hpp"

namespace {

namespace fs = std::filesystem;
namespace sec = duo::security;
using duo::test::openssl;
using duo::test::read_file;
using duo::test::Scratch;
using duo::test::write_file;
using testing::HasSubstr;
using Clock = std::chrono::system_clock;

//! Two keystores (ours and a stranger's), made once; each test breaks a copy of an enclave.
class IdentityCheck : public testing::Test {
 protected:
  static void SetUpTestSuite() {
    shared_ = new Scratch;
    sec::create_keystore(shared_->path() / "ks");
    sec::create_keystore(shared_->path() / "other");
  }
  static void TearDownTestSuite() { delete shared_; }

  void SetUp() override { fs::copy(shared_->path() / "ks", ks_, fs::copy_options::recursive); }
  fs::path other() const { return shared_->path() / "other"; }
  sec::EnclaveFiles files(const std::string& id) const { return sec::enclave_files(ks_, id); }

  //! check_identity's refusal of `id` ("" when it passed).
  std::string refusal(const std::string& id) const { return refusal(files(id), id); }
  static std::string refusal(const sec::EnclaveFiles& f, const std::string& id) {
    try {
      sec::check_identity(f, id);
    } catch (const std::invalid_argument& e) {
      const std::string what = e.what();
      EXPECT_EQ(what.find('\n'), std::string::npos) << "one line: " << what;
      EXPECT_EQ(what.rfind("identity " + id + ": ", 0), 0u) << what;
      return what;
    }
    return "";
  }

  static inline Scratch* shared_{nullptr};
  Scratch scratch_;
  fs::path ks_{scratch_ / "ks"};
};

TEST_F(IdentityCheck, EveryFreshIdentityPasses) {
  for (const auto& id : sec::standard_identities()) EXPECT_EQ(refusal(id), "") << id;
}

TEST_F(IdentityCheck, AMissingFile) {
  fs::remove(files("planner").governance);
  EXPECT_THAT(refusal("planner"), HasSubstr("governance.p7s is missing"));
  fs::remove(files("monitor").private_key);
  EXPECT_THAT(refusal("monitor"), HasSubstr("monitor/key.pem is missing"));
  // The CRL is optional (a keystore made before it, or one without).
  fs::remove(files("operator").crl);
  EXPECT_EQ(refusal("operator"), "");
}

TEST_F(IdentityCheck, AKeyOthersMayRead) {
  fs::permissions(files("planner").private_key, fs::perms(0644), fs::perm_options::replace);
  EXPECT_THAT(refusal("planner"),
              HasSubstr("key.pem is readable by others (mode 0644): chmod 600 it"));
  fs::permissions(files("planner").private_key, fs::perms(0620), fs::perm_options::replace);
  EXPECT_THAT(refusal("planner"), HasSubstr("writable by others (mode 0620)"));
  // Group read is how a Pi shares it with the duo user (0640 root:duo).
  fs::permissions(files("planner").private_key, fs::perms(0640), fs::perm_options::replace);
  EXPECT_EQ(refusal("planner"), "");
}

TEST_F(IdentityCheck, ACertificateFromAnotherKeystoresCa) {
  const auto f = files("controller-left");
  const auto stranger = sec::enclave_files(other(), "controller-left");
  fs::copy_file(stranger.certificate, f.certificate, fs::copy_options::overwrite_existing);
  fs::copy_file(stranger.private_key, f.private_key, fs::copy_options::overwrite_existing);
  EXPECT_THAT(refusal("controller-left"),
              HasSubstr("cert.pem is signed by another CA than identity_ca.cert.pem"));
}

TEST_F(IdentityCheck, AnExpiredCertificateSaysWhen) {
  const auto when = *sec::parse_utc_time("2020-01-01");
  sec::create_identity(ks_, "bridge-right", {"", when, true});
  EXPECT_THAT(refusal("bridge-right"), HasSubstr("cert.pem expired on 2020-01-01 00:00:00 UTC"));
}

TEST_F(IdentityCheck, AKeyThatIsNotTheCertificates) {
  fs::copy_file(files("monitor").private_key, files("planner").private_key,
                fs::copy_options::overwrite_existing);
  EXPECT_THAT(refusal("planner"), HasSubstr("key.pem is not the key of cert.pem"));
}

TEST_F(IdentityCheck, ACertificateForSomeoneElse) {
  EXPECT_THAT(refusal(files("planner"), "operator"),
              HasSubstr("cert.pem is for CN=planner, not CN=operator"));
}

TEST_F(IdentityCheck, PermissionsChangedAfterSigning) {
  const auto f = files("monitor");
  auto p7s = read_file(f.permissions);
  const auto at = p7s.find("<topic>rt/duo/stop</topic>");
  ASSERT_NE(at, std::string::npos);
  p7s.replace(at, 26, "<topic>rt/duo/*</topic>   ");  // same length: only the signature tells
  write_file(f.permissions, p7s);
  EXPECT_THAT(refusal("monitor"), HasSubstr("permissions.p7s was changed after it was signed"));
}

TEST_F(IdentityCheck, PermissionsAnIdentitySignedItself) {
  // The chain-of-trust hole of Fast DDS 2.9.1 (no PKCS7_NOINTERN): with ONE CA, as SROS2
  // makes, the monitor's own key signs itself a grant to drive the wheels, and the
  // verification Fast DDS does accepts it. Rebuild that enclave: the identity CA is also its
  // permissions CA.
  const auto f = files("monitor");
  const auto ca = ks_ / "public/identity_ca.cert.pem";
  fs::copy_file(ca, f.permissions_ca, fs::copy_options::overwrite_existing);
  const sec::Grant everything{{"*"}, {"*"}};
  const auto forged =
      sec::permissions_xml("monitor", everything, Clock::now() - std::chrono::days(1),
                           Clock::now() + std::chrono::days(1));
  write_file(f.permissions, sec::sign_document(forged, f.certificate, f.private_key));
  // What Fast DDS 2.9.1 runs (PKCS7_verify without NOINTERN) takes it ...
  const auto fast_dds = openssl({"smime", "-verify", "-text", "-CAfile", f.permissions_ca.string(),
                                 "-in", f.permissions.string()});
  EXPECT_EQ(fast_dds.exit_code, 0) << fast_dds.output;
  EXPECT_THAT(fast_dds.output, HasSubstr("Verification successful"));
  // ... the document check does not (NOINTERN: only the CA itself may sign) ...
  try {
    sec::verified_document(f.permissions, f.permissions_ca);
    ADD_FAILURE() << "a document signed by an identity's key verified";
  } catch (const std::invalid_argument& e) {
    EXPECT_THAT(e.what(), HasSubstr("permissions.p7s is signed by another key than the "
                                    "permissions CA's (permissions_ca.cert.pem)"));
  }
  // ... and the pre-flight refuses the single CA before it reads any document.
  EXPECT_THAT(refusal("monitor"), HasSubstr("permissions_ca.cert.pem is the identity CA"));
}

TEST_F(IdentityCheck, APermissionsCaThatMayIssueCertificates) {
  // A CA of its own, but one that may sign certificates (SROS2's has no keyUsage at all).
  const auto other_ks = other();
  const auto f = files("planner");
  fs::copy_file(other_ks / "public/identity_ca.cert.pem", f.permissions_ca,
                fs::copy_options::overwrite_existing);
  EXPECT_THAT(refusal("planner"),
              HasSubstr("permissions_ca.cert.pem may issue certificates (no keyUsage, or "
                        "keyCertSign)"));
}

TEST_F(IdentityCheck, PermissionsSignedWithAnIdentityKeyInOurTwoCaKeystore) {
  const auto f = files("monitor");
  const sec::Grant everything{{"*"}, {"*"}};
  const auto forged =
      sec::permissions_xml("monitor", everything, Clock::now() - std::chrono::days(1),
                           Clock::now() + std::chrono::days(1));
  write_file(f.permissions, sec::sign_document(forged, f.certificate, f.private_key));
  EXPECT_THAT(refusal("monitor"), HasSubstr("permissions.p7s is signed by another key"));
}

TEST_F(IdentityCheck, GovernanceFromAnotherKeystore) {
  fs::copy_file(other() / "enclaves/governance.p7s", files("planner").governance,
                fs::copy_options::overwrite_existing);
  EXPECT_THAT(refusal("planner"), HasSubstr("governance.p7s is signed by another key"));
}

TEST_F(IdentityCheck, PermissionsWithoutAGrantForTheIdentity) {
  fs::copy_file(files("planner").permissions, files("operator").permissions,
                fs::copy_options::overwrite_existing);
  EXPECT_THAT(refusal("operator"), HasSubstr("permissions.p7s has no grant for CN=operator"));
}

TEST_F(IdentityCheck, AGrantOutsideItsValidity) {
  const auto f = files("planner");
  const auto old =
      sec::permissions_xml("planner", *sec::standard_grant("planner"),
                           *sec::parse_utc_time("2020-01-01"), *sec::parse_utc_time("2021-01-01"));
  write_file(f.permissions, sec::sign_document(old, ks_ / "public/permissions_ca.cert.pem",
                                               ks_ / "private/permissions_ca.key.pem"));
  EXPECT_THAT(refusal("planner"),
              HasSubstr("the grant for CN=planner is valid from 2020-01-01T00:00:00 to "
                        "2021-01-01T00:00:00 (UTC), not now"));
}

TEST_F(IdentityCheck, ARevokedCertificate) {
  const auto before = read_file(files("sim").certificate);
  sec::create_identity(ks_, "sim", {"", {}, true});
  write_file(files("sim").certificate, before);
  EXPECT_THAT(refusal("sim"), HasSubstr("cert.pem is revoked"));
}

TEST_F(IdentityCheck, GarbageInsteadOfACertificate) {
  write_file(files("planner").certificate, "not a certificate\n");
  EXPECT_THAT(refusal("planner"), HasSubstr("cert.pem is not a PEM certificate"));
  write_file(files("monitor").permissions, "hello\n");
  EXPECT_THAT(refusal("monitor"), HasSubstr("permissions.p7s is not an S/MIME signed document"));
}

TEST_F(IdentityCheck, TheSummary) {
  const auto s = sec::check_identity_summary(files("controller-left"), "controller-left");
  EXPECT_EQ(s.subject, "CN=controller-left");
  EXPECT_EQ(s.publish, sec::standard_grant("controller-left")->publish);
  EXPECT_GT(s.not_after, Clock::now() + std::chrono::days(9 * 365));
}

}  // namespace
