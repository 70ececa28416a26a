#include "duo/security/identity_check.hpp"

#include <openssl/err.h>
#include <openssl/x509_vfy.h>
#include <openssl/x509v3.h>

#include <ctime>
#include <stdexcept>

#include "duo/common/input.hpp"
#include "duo/security/documents.hpp"
#include "model.hpp"
#include "ssl.hpp"

namespace duo::security {
namespace {

namespace fs = std::filesystem;
using namespace detail;
using Clock = std::chrono::system_clock;

std::string file_name(const fs::path& p) { return input::printable_path(p.filename()); }

std::string octal(fs::perms p) {
  char out[8];
  std::snprintf(out, sizeof out, "%04o", static_cast<unsigned>(p) & 07777u);
  return out;
}

//! cert.pem against identity_ca.cert.pem (and its CRL when the enclave has one), with the flags
//! of Fast DDS's PKIDH (verify_certificate). "" when it verifies.
std::string certificate_problem(X509* cert, const EnclaveFiles& f) {
  const auto ca = load_certificate(f.identity_ca);
  Store store(X509_STORE_new());
  X509_STORE_add_cert(store.get(), ca.get());
  unsigned long flags = X509_V_FLAG_CHECK_SS_SIGNATURE | X509_V_FLAG_POLICY_CHECK;
  std::error_code ec;
  if (fs::exists(f.crl, ec)) {
    const auto crl = load_crl(f.crl);
    X509_STORE_add_crl(store.get(), crl.get());
    flags |= X509_V_FLAG_CRL_CHECK;
  }
  StoreContext ctx(X509_STORE_CTX_new());
  if (!ctx || X509_STORE_CTX_init(ctx.get(), store.get(), cert, nullptr) != 1) {
    return "cannot be checked: " + openssl_error();
  }
  X509_STORE_CTX_set_flags(ctx.get(), flags);
  if (X509_verify_cert(ctx.get()) == 1) return {};
  const int error = X509_STORE_CTX_get_error(ctx.get());
  const int depth = X509_STORE_CTX_get_error_depth(ctx.get());
  ERR_clear_error();
  const auto cert_name = file_name(f.certificate);
  const auto ca_name = file_name(f.identity_ca);
  X509* at = X509_STORE_CTX_get_current_cert(ctx.get());
  const auto who = depth == 0 ? cert_name : ca_name;
  switch (error) {
    case X509_V_ERR_CERT_HAS_EXPIRED:
      return who + " expired on " +
             format_utc_time(to_time_point(X509_get0_notAfter(at != nullptr ? at : cert)));
    case X509_V_ERR_CERT_NOT_YET_VALID:
      return who + " is not valid before " +
             format_utc_time(to_time_point(X509_get0_notBefore(at != nullptr ? at : cert)));
    case X509_V_ERR_UNABLE_TO_GET_ISSUER_CERT_LOCALLY:
    case X509_V_ERR_UNABLE_TO_GET_ISSUER_CERT:
    case X509_V_ERR_UNABLE_TO_VERIFY_LEAF_SIGNATURE:
    case X509_V_ERR_CERT_SIGNATURE_FAILURE:
    case X509_V_ERR_DEPTH_ZERO_SELF_SIGNED_CERT:
    case X509_V_ERR_SELF_SIGNED_CERT_IN_CHAIN:
      return cert_name + " is signed by another CA than " + ca_name;
    case X509_V_ERR_CERT_REVOKED:
      return cert_name + " is revoked (" + file_name(f.crl) + ")";
    case X509_V_ERR_CRL_HAS_EXPIRED:
    case X509_V_ERR_CRL_NOT_YET_VALID:
    case X509_V_ERR_UNABLE_TO_GET_CRL:
    case X509_V_ERR_CRL_SIGNATURE_FAILURE:
      return file_name(f.crl) + " is not a valid CRL of " + ca_name + " (" +
             X509_verify_cert_error_string(error) + ")";
    default:
      return cert_name + " does not verify against " + ca_name + " (" +
             X509_verify_cert_error_string(error) + ")";
  }
}

bool in_time(const GrantDocument& g, std::time_t now, bool local) {
  const auto from = grant_time(g.not_before, local);
  const auto to = grant_time(g.not_after, local);
  return from && to && *from <= now && now <= *to;
}

//! The grant Fast DDS would take: the first valid now (as it reads the times: local time) whose
//! subject is the certificate's.
const GrantDocument* grant_of(const std::vector<GrantDocument>& grants, const std::string& subject,
                              std::time_t now) {
  for (const auto& g : grants) {
    if (in_time(g, now, true) && same_subject(g.subject_name, subject)) return &g;
  }
  return nullptr;
}

struct Loaded {
  std::string subject;
  Certificate cert;
  std::vector<TopicRule> governance;
  std::vector<GrantDocument> grants;
};

//! The certificate's subject and both documents, verified against the permissions CA; throws
//! std::invalid_argument naming the file.
Loaded load_documents(const EnclaveFiles& f) {
  Loaded l;
  l.cert = load_certificate(f.certificate);
  l.subject = rfc2253_subject(l.cert.get());
  const auto permissions = verified_document(f.permissions, f.permissions_ca);
  try {
    l.grants = parse_permissions(permissions);
  } catch (const std::invalid_argument& e) {
    throw std::invalid_argument(file_name(f.permissions) +
                                " is not a permissions document: " + e.what());
  }
  const auto governance = verified_document(f.governance, f.permissions_ca);
  try {
    l.governance = parse_governance(governance);
  } catch (const std::invalid_argument& e) {
    throw std::invalid_argument(file_name(f.governance) +
                                " is not a governance document: " + e.what());
  }
  return l;
}

}  // namespace

IdentitySummary check_identity_summary(const EnclaveFiles& f, std::string_view identity) {
  const std::string id(identity);
  const auto fail = [&](const std::string& what) {
    throw std::invalid_argument("identity " + id + ": " + what);
  };
  try {
    std::error_code ec;
    if (!fs::is_directory(f.dir, ec)) {
      fail(input::printable_path(f.dir) + " is missing (no such identity there)");
    }
    for (const auto* file : {&f.identity_ca, &f.certificate, &f.private_key, &f.permissions_ca,
                             &f.governance, &f.permissions}) {
      if (!fs::is_regular_file(*file, ec)) fail(input::printable_path(*file) + " is missing");
    }
    // As ssh does for its keys; group read stays possible (0640 root:duo on a Pi).
    const auto mode = fs::status(f.private_key, ec).permissions();
    using P = fs::perms;
    if ((mode & (P::others_read | P::others_write | P::group_write)) != P::none) {
      fail(input::printable_path(f.private_key) + " is " +
           ((mode & P::others_read) != P::none ? "readable by others" : "writable by others") +
           " (mode " + octal(mode) + "): chmod 600 it");
    }

    const auto cert = load_certificate(f.certificate);
    if (const auto problem = certificate_problem(cert.get(), f); !problem.empty()) fail(problem);
    const auto subject = rfc2253_subject(cert.get());
    if (subject != "CN=" + id) {
      fail(file_name(f.certificate) + " is for " + subject + ", not CN=" + id);
    }
    const auto key = load_private_key(f.private_key);
    if (X509_check_private_key(cert.get(), key.get()) != 1) {
      ERR_clear_error();
      fail(file_name(f.private_key) + " is not the key of " + file_name(f.certificate));
    }

    // Fast DDS 2.9.1 verifies a peer's permissions without PKCS7_NOINTERN: any certificate
    // its permissions CA vouches for may sign them. Only a CA that vouches for none is safe.
    const auto identity_ca = load_certificate(f.identity_ca);
    const auto permissions_ca = load_certificate(f.permissions_ca);
    if (X509_cmp(identity_ca.get(), permissions_ca.get()) == 0 ||
        EVP_PKEY_eq(X509_get0_pubkey(identity_ca.get()), X509_get0_pubkey(permissions_ca.get())) ==
            1) {
      fail(file_name(f.permissions_ca) + " is the identity CA: with one CA every identity may " +
           "sign itself permissions (make the keystore with duo security create-keystore)");
    }
    if ((X509_get_key_usage(permissions_ca.get()) & KU_KEY_CERT_SIGN) != 0) {
      fail(file_name(f.permissions_ca) + " may issue certificates (no keyUsage, or keyCertSign): " +
           "every identity it issued could sign itself permissions");
    }

    const auto docs = load_documents(f);
    const std::time_t now = std::time(nullptr);
    std::vector<const GrantDocument*> mine;
    for (const auto& g : docs.grants) {
      if (same_subject(g.subject_name, subject)) mine.push_back(&g);
    }
    if (mine.empty()) fail(file_name(f.permissions) + " has no grant for " + subject);
    const GrantDocument* grant = nullptr;
    for (const auto* g : mine) {
      // Valid now both in UTC (what it means) and in local time (how Fast DDS 2.9.1 reads it).
      if (in_time(*g, now, false) && in_time(*g, now, true)) {
        grant = g;
        break;
      }
    }
    if (grant == nullptr) {
      const auto* g = mine.front();
      if (!grant_time(g->not_before, false) || !grant_time(g->not_after, false)) {
        fail(file_name(f.permissions) + ": the grant for " + subject +
             " has an unreadable validity");
      }
      std::string why = file_name(f.permissions) + ": the grant for " + subject +
                        " is valid from " + g->not_before + " to " + g->not_after +
                        " (UTC), not now";
      if (in_time(*g, now, false)) {
        why += " as Fast DDS 2.9.1 reads it, in local time (set TZ=UTC)";
      }
      fail(why);
    }
    IdentitySummary s;
    s.subject = subject;
    s.not_after = to_time_point(X509_get0_notAfter(cert.get()));
    for (const auto& rule : grant->rules) {
      if (!rule.allow) continue;
      for (const auto& c : rule.publish)
        s.publish.insert(s.publish.end(), c.topics.begin(), c.topics.end());
      for (const auto& c : rule.subscribe) {
        s.subscribe.insert(s.subscribe.end(), c.topics.begin(), c.topics.end());
      }
    }
    return s;
  } catch (const std::invalid_argument& e) {
    const std::string what = e.what();
    if (what.rfind("identity " + id + ": ", 0) == 0) throw;
    fail(what);
  }
  return {};  // not reached: fail throws
}

void check_identity(const EnclaveFiles& files, std::string_view identity) {
  (void)check_identity_summary(files, identity);
}

std::string permission_problem(const EnclaveFiles& files, std::string_view identity,
                               const std::string& dds_topic, bool publish) {
  Loaded docs;
  try {
    docs = load_documents(files);
  } catch (const std::invalid_argument& e) {
    return e.what();
  }
  // GovernanceParser's rules: the first whose expression matches, either way round.
  const TopicRule* rule = nullptr;
  for (const auto& r : docs.governance) {
    if (topic_matches(r.expression, dds_topic) || topic_matches(dds_topic, r.expression)) {
      rule = &r;
      break;
    }
  }
  if (rule == nullptr) return "no governance rule covers " + dds_topic;
  if (!(publish ? rule->write_access_control : rule->read_access_control)) return {};
  const auto* grant = grant_of(docs.grants, docs.subject, std::time(nullptr));
  if (grant == nullptr) {
    return "permissions.p7s has no grant valid now for " + docs.subject + " (identity " +
           std::string(identity) + ")";
  }
  const std::string verb = publish ? "publish" : "subscribe";
  for (const auto& r : grant->rules) {
    const auto& criteria = publish ? r.publish : r.subscribe;
    bool listed = false;
    for (const auto& c : criteria) {
      for (const auto& t : c.topics) listed = listed || topic_matches(t, dds_topic);
    }
    if (!listed) continue;
    if (!r.allow) return verb + " " + dds_topic + " is denied by a deny rule";
    // Our endpoints have no partition: the rule must allow the empty one.
    for (const auto& c : criteria) {
      for (const auto& p : c.partitions) {
        if (topic_matches(p, "")) return {};
      }
    }
    return "the rule that lets it " + verb + " " + dds_topic + " names partitions, ours have none";
  }
  return "no rule lets it " + verb + " " + dds_topic;
}

}  // namespace duo::security
