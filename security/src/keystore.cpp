#include "duo/security/keystore.hpp"

#include <openssl/err.h>
#include <openssl/pem.h>
#include <openssl/rand.h>
#include <openssl/x509v3.h>

#include <algorithm>
#include <ctime>
#include <stdexcept>

#include "duo/common/input.hpp"
#include "duo/common/log.hpp"
#include "duo/security/documents.hpp"
#include "duo/security/roles.hpp"
#include "ssl.hpp"

namespace duo::security {
namespace {

namespace fs = std::filesystem;
using namespace detail;
using Clock = std::chrono::system_clock;
using Days = std::chrono::days;

// The keystore's own files (keystore.hpp).
struct Layout {
  fs::path root;
  fs::path public_dir() const { return root / "public"; }
  fs::path private_dir() const { return root / "private"; }
  fs::path enclaves() const { return root / "enclaves"; }
  fs::path identity_ca() const { return public_dir() / "identity_ca.cert.pem"; }
  fs::path permissions_ca() const { return public_dir() / "permissions_ca.cert.pem"; }
  fs::path crl() const { return public_dir() / "identity_ca.crl.pem"; }
  fs::path identity_ca_key() const { return private_dir() / "identity_ca.key.pem"; }
  fs::path permissions_ca_key() const { return private_dir() / "permissions_ca.key.pem"; }
  fs::path governance_xml() const { return enclaves() / "governance.xml"; }
  fs::path governance() const { return enclaves() / "governance.p7s"; }
};

constexpr auto kBackDate = Days(1);  // as SROS2: a clock (or TZ) a little behind still accepts it
constexpr auto kCaLifetime = Days(20 * 365);
constexpr auto kIdentityLifetime = Days(10 * 365);

Clock::time_point whole_seconds(Clock::time_point t) {
  return Clock::from_time_t(Clock::to_time_t(t));
}

Key new_key() {
  Key k(EVP_EC_gen("prime256v1"));  // DDS Security 9.3.1's curve
  if (!k) throw std::runtime_error("cannot make a key: " + openssl_error());
  return k;
}

void add_extension(X509* x, X509* issuer, int nid, const char* value) {
  X509V3_CTX ctx;
  X509V3_set_ctx(&ctx, issuer != nullptr ? issuer : x, x, nullptr, nullptr, 0);
  Extension e(X509V3_EXT_conf_nid(nullptr, &ctx, nid, value));
  if (!e || X509_add_ext(x, e.get(), -1) != 1) {
    throw std::runtime_error(std::string("cannot add extension ") + value + ": " + openssl_error());
  }
}

struct CertificateRequest {
  std::string common_name;
  EVP_PKEY* key{nullptr};         // its public half goes in
  X509* issuer{nullptr};          // nullptr: self-signed
  EVP_PKEY* issuer_key{nullptr};  // the signer
  Clock::time_point not_before, not_after;
  bool ca{false};
  const char* key_usage{nullptr};
};

Certificate make_certificate(const CertificateRequest& r) {
  Certificate x(X509_new());
  if (!x) throw std::runtime_error("out of memory");
  X509_set_version(x.get(), 2);  // v3
  BigNum serial(BN_new());
  // 159 random bits: positive, at most 20 octets (RFC 5280), unguessable.
  if (!serial || BN_rand(serial.get(), 159, BN_RAND_TOP_ANY, BN_RAND_BOTTOM_ANY) != 1 ||
      BN_to_ASN1_INTEGER(serial.get(), X509_get_serialNumber(x.get())) == nullptr) {
    throw std::runtime_error("cannot make a serial number: " + openssl_error());
  }
  ASN1_TIME_set(X509_getm_notBefore(x.get()), Clock::to_time_t(r.not_before));
  ASN1_TIME_set(X509_getm_notAfter(x.get()), Clock::to_time_t(r.not_after));
  X509_NAME* name = X509_get_subject_name(x.get());
  X509_NAME_add_entry_by_txt(name, "CN", MBSTRING_ASC,
                             reinterpret_cast<const unsigned char*>(r.common_name.c_str()), -1, -1,
                             0);
  X509_set_issuer_name(x.get(), r.issuer != nullptr ? X509_get_subject_name(r.issuer) : name);
  X509_set_pubkey(x.get(), r.key);
  add_extension(x.get(), r.issuer, NID_basic_constraints,
                r.ca ? "critical,CA:TRUE,pathlen:0" : "critical,CA:FALSE");
  add_extension(x.get(), r.issuer, NID_key_usage, r.key_usage);
  add_extension(x.get(), r.issuer, NID_subject_key_identifier, "hash");
  add_extension(x.get(), r.issuer, NID_authority_key_identifier, "keyid:always");
  if (X509_sign(x.get(), r.issuer_key, EVP_sha256()) == 0) {
    throw std::runtime_error("cannot sign a certificate: " + openssl_error());
  }
  return x;
}

//! The identity CA's CRL: every serial `old` revoked, plus `revoke` (may be null).
std::string make_crl(X509* ca, EVP_PKEY* ca_key, X509_CRL* old, const ASN1_INTEGER* revoke) {
  Crl crl(X509_CRL_new());
  if (!crl) throw std::runtime_error("out of memory");
  X509_CRL_set_version(crl.get(), 1);  // v2
  X509_CRL_set_issuer_name(crl.get(), X509_get_subject_name(ca));
  const auto now = Clock::now();
  ASN1_TIME* last = ASN1_TIME_set(nullptr, Clock::to_time_t(now - kBackDate));
  X509_CRL_set1_lastUpdate(crl.get(), last);
  ASN1_TIME_free(last);
  // Valid as long as the CA: OpenSSL refuses every certificate once a CRL is past nextUpdate,
  // and nothing here re-issues the CRL on a schedule.
  X509_CRL_set1_nextUpdate(crl.get(), X509_get0_notAfter(ca));
  const auto add = [&](const ASN1_INTEGER* serial, const ASN1_TIME* when) {
    Revoked r(X509_REVOKED_new());
    X509_REVOKED_set_serialNumber(r.get(), const_cast<ASN1_INTEGER*>(serial));
    X509_REVOKED_set_revocationDate(r.get(), const_cast<ASN1_TIME*>(when));
    X509_CRL_add0_revoked(crl.get(), r.release());
  };
  if (old != nullptr) {
    const STACK_OF(X509_REVOKED)* revoked = X509_CRL_get_REVOKED(old);
    for (int i = 0; i < sk_X509_REVOKED_num(revoked); ++i) {
      const X509_REVOKED* r = sk_X509_REVOKED_value(revoked, i);
      add(X509_REVOKED_get0_serialNumber(r), X509_REVOKED_get0_revocationDate(r));
    }
  }
  if (revoke != nullptr) {
    ASN1_TIME* when = ASN1_TIME_set(nullptr, Clock::to_time_t(now));
    add(revoke, when);
    ASN1_TIME_free(when);
  }
  X509_CRL_sort(crl.get());
  if (X509_CRL_sign(crl.get(), ca_key, EVP_sha256()) == 0) {
    throw std::runtime_error("cannot sign the CRL: " + openssl_error());
  }
  return to_pem(crl.get());
}

void copy_public(const fs::path& from, const fs::path& to) {
  write_public_file(to, read_text(from));
}

void require(const fs::path& file, const std::string& why) {
  std::error_code ec;
  if (!fs::is_regular_file(file, ec)) {
    throw std::invalid_argument(input::printable_path(file) + " is missing" + why);
  }
}

//! The serial of the certificate in `enclave`, when the identity CA issued it (else nullptr:
//! nothing of ours to revoke).
Certificate issued_certificate(const fs::path& cert_file, X509* ca) {
  try {
    auto cert = load_certificate(cert_file);
    Key ca_public(X509_get_pubkey(ca));
    if (X509_verify(cert.get(), ca_public.get()) == 1) return cert;
  } catch (const std::invalid_argument&) {
  }
  ERR_clear_error();
  return nullptr;
}

}  // namespace

EnclaveFiles enclave_files_in(const fs::path& d) {
  return {d,
          d / "identity_ca.cert.pem",
          d / "cert.pem",
          d / "key.pem",
          d / "permissions_ca.cert.pem",
          d / "governance.p7s",
          d / "permissions.p7s",
          d / "identity_ca.crl.pem"};
}

EnclaveFiles enclave_files(const fs::path& keystore, std::string_view identity) {
  return enclave_files_in(keystore / "enclaves" / std::string(identity));
}

void create_keystore(const fs::path& dir) {
  std::error_code ec;
  if (fs::exists(dir, ec) && !(fs::is_directory(dir, ec) && fs::is_empty(dir, ec))) {
    throw std::invalid_argument(input::printable_path(dir) +
                                " exists and is not empty: a keystore is made in a new directory");
  }
  const Layout ks{dir};
  fs::create_directories(ks.public_dir());
  fs::create_directories(ks.enclaves());
  fs::create_directory(ks.private_dir());
  fs::permissions(ks.private_dir(), fs::perms::owner_all, fs::perm_options::replace);

  const auto now = whole_seconds(Clock::now());
  const auto identity_key = new_key();
  const auto identity_ca =
      make_certificate({"TetherDuo identity CA", identity_key.get(), nullptr, identity_key.get(),
                        now - kBackDate, now + kCaLifetime, true, "critical,keyCertSign,cRLSign"});
  // Signs documents only: digitalSignature, or PKCS7_verify refuses it ("unsuitable
  // certificate purpose"); no keyCertSign, so it can never vouch for a certificate.
  const auto permissions_key = new_key();
  const auto permissions_ca = make_certificate(
      {"TetherDuo permissions CA", permissions_key.get(), nullptr, permissions_key.get(),
       now - kBackDate, now + kCaLifetime, true, "critical,digitalSignature"});
  write_private_key(ks.identity_ca_key(), identity_key.get());
  write_private_key(ks.permissions_ca_key(), permissions_key.get());
  write_public_file(ks.identity_ca(), to_pem(identity_ca.get()));
  write_public_file(ks.permissions_ca(), to_pem(permissions_ca.get()));
  write_public_file(ks.crl(), make_crl(identity_ca.get(), identity_key.get(), nullptr, nullptr));
  const auto governance = governance_xml();
  write_public_file(ks.governance_xml(), governance);
  write_public_file(ks.governance(),
                    sign_document(governance, ks.permissions_ca(), ks.permissions_ca_key()));
  for (const auto& id : standard_identities()) create_identity(dir, id, {});
}

void create_identity(const fs::path& keystore, std::string_view name,
                     const IdentityOptions& options) {
  if (const auto problem = identity_problem(name); !problem.empty()) {
    throw std::invalid_argument(problem + ", got '" + input::printable(name) + "'");
  }
  const std::string id(name);
  const std::string role = options.role.empty() ? id : options.role;
  const auto grant = options.grant ? options.grant : standard_grant(role);
  if (!grant) {
    std::string known;
    for (const auto& r : standard_identities()) known += (known.empty() ? "" : ", ") + r;
    throw std::invalid_argument(
        options.role.empty()
            ? "'" + id + "' is not a standard identity: give it a role (one of " + known + ")"
            : "unknown role '" + input::printable(role) + "' (one of " + known + ")");
  }
  const Layout ks{keystore};
  const std::string where = ": not a keystore (duo security create-keystore makes one)";
  require(ks.identity_ca(), where);
  require(ks.permissions_ca(), where);
  require(ks.governance(), where);
  const std::string keys = ": identities are made where the CA keys are";
  require(ks.identity_ca_key(), keys);
  require(ks.permissions_ca_key(), keys);

  const fs::path enclave = ks.enclaves() / id;
  std::error_code ec;
  const bool existing = fs::exists(enclave, ec);
  if (existing && !options.replace) {
    throw std::invalid_argument("identity " + id + " exists in " + input::printable_path(keystore) +
                                " (--force replaces it and revokes its certificate)");
  }

  const auto ca = load_certificate(ks.identity_ca());
  const auto ca_key = load_private_key(ks.identity_ca_key());
  const auto now = whole_seconds(Clock::now());
  const auto not_after = whole_seconds(options.not_after.value_or(now + kIdentityLifetime));
  const auto ca_not_after = to_time_point(X509_get0_notAfter(ca.get()));
  if (not_after > ca_not_after) {
    throw std::invalid_argument("identity " + id + " would outlive the identity CA (valid until " +
                                format_utc_time(ca_not_after) + ")");
  }
  // An identity made expired (tests, a revocation by hand) still has notBefore < notAfter.
  const auto not_before = std::min(now - kBackDate, not_after - kBackDate);

  const fs::path staging = ks.enclaves() / ("." + id + ".new");
  fs::remove_all(staging);
  fs::create_directory(staging);
  const auto files = enclave_files_in(staging);
  const auto key = new_key();
  write_private_key(files.private_key, key.get());
  const auto cert = make_certificate({id, key.get(), ca.get(), ca_key.get(), not_before, not_after,
                                      false, "critical,digitalSignature"});
  write_public_file(files.certificate, to_pem(cert.get()));
  // The grant's validity is the certificate's (as SROS2 writes it).
  const auto permissions = permissions_xml(id, *grant, not_before, not_after);
  write_public_file(staging / "permissions.xml", permissions);
  write_public_file(files.permissions,
                    sign_document(permissions, ks.permissions_ca(), ks.permissions_ca_key()));
  copy_public(ks.identity_ca(), files.identity_ca);
  copy_public(ks.permissions_ca(), files.permissions_ca);
  copy_public(ks.governance(), files.governance);

  bool revoked = false;
  if (existing) {
    if (const auto old = issued_certificate(enclave / "cert.pem", ca.get())) {
      Crl crl;
      if (fs::exists(ks.crl(), ec)) crl = load_crl(ks.crl());
      write_public_file(
          ks.crl(), make_crl(ca.get(), ca_key.get(), crl.get(), X509_get0_serialNumber(old.get())));
      revoked = true;
    }
  }
  if (fs::exists(ks.crl(), ec)) copy_public(ks.crl(), files.crl);
  fs::remove_all(enclave);
  fs::rename(staging, enclave);
  if (revoked) {
    // Every peer checks a certificate against its own copy of the CRL: every enclave gets it.
    for (const auto& e : fs::directory_iterator(ks.enclaves())) {
      if (e.is_directory() && e.path().filename().string()[0] != '.') {
        copy_public(ks.crl(), e.path() / "identity_ca.crl.pem");
      }
    }
  }
}

std::optional<Clock::time_point> parse_utc_time(std::string_view text) {
  std::tm tm{};
  char* end = nullptr;
  const std::string s(text);
  if (s.size() == 10) {
    end = strptime(s.c_str(), "%Y-%m-%d", &tm);
  } else if (s.size() == 20 && s.back() == 'Z') {
    end = strptime(s.c_str(), "%Y-%m-%dT%H:%M:%SZ", &tm);
  }
  if (end == nullptr || *end != '\0') return std::nullopt;
  const int year = tm.tm_year, month = tm.tm_mon, day = tm.tm_mday;
  const std::time_t t = timegm(&tm);
  // strptime takes 2027-02-31; timegm would roll it into March.
  std::tm back{};
  gmtime_r(&t, &back);
  if (back.tm_year != year || back.tm_mon != month || back.tm_mday != day) return std::nullopt;
  return Clock::from_time_t(t);
}

std::string format_utc_time(Clock::time_point t) {
  const std::time_t s = Clock::to_time_t(t);
  std::tm tm{};
  gmtime_r(&s, &tm);
  char out[40];
  std::strftime(out, sizeof out, "%Y-%m-%d %H:%M:%S UTC", &tm);
  return out;
}

}  // namespace duo::security
