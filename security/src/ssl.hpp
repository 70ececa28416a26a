#pragma once
// OpenSSL's objects owned by unique_ptr, and the file reading and writing the keystore and the
// pre-flight share.

#include <openssl/bio.h>
#include <openssl/bn.h>
#include <openssl/evp.h>
#include <openssl/pkcs7.h>
#include <openssl/x509.h>

#include <chrono>
#include <filesystem>
#include <memory>
#include <string>

namespace duo::security::detail {

template <auto Free>
struct Deleter {
  template <typename T>
  void operator()(T* p) const {
    Free(p);
  }
};
using Bio = std::unique_ptr<BIO, Deleter<BIO_free_all>>;
using Certificate = std::unique_ptr<X509, Deleter<X509_free>>;
using Key = std::unique_ptr<EVP_PKEY, Deleter<EVP_PKEY_free>>;
using Crl = std::unique_ptr<X509_CRL, Deleter<X509_CRL_free>>;
using Pkcs7 = std::unique_ptr<PKCS7, Deleter<PKCS7_free>>;
using Store = std::unique_ptr<X509_STORE, Deleter<X509_STORE_free>>;
using StoreContext = std::unique_ptr<X509_STORE_CTX, Deleter<X509_STORE_CTX_free>>;
using BigNum = std::unique_ptr<BIGNUM, Deleter<BN_free>>;
using Extension = std::unique_ptr<X509_EXTENSION, Deleter<X509_EXTENSION_free>>;
using Revoked = std::unique_ptr<X509_REVOKED, Deleter<X509_REVOKED_free>>;
struct CertificatesFree {
  void operator()(STACK_OF(X509) * s) const { sk_X509_pop_free(s, X509_free); }
};
using Certificates = std::unique_ptr<STACK_OF(X509), CertificatesFree>;

//! OpenSSL's error queue as one phrase (the first reason), emptied; `fallback` when empty.
std::string openssl_error(const std::string& fallback = "OpenSSL failed");

//! The whole file; throws std::invalid_argument "<file>: <why>".
std::string read_text(const std::filesystem::path& file);
//! A PEM certificate, key or CRL; throws std::invalid_argument "<file> is not a PEM ...".
Certificate load_certificate(const std::filesystem::path& file);
Key load_private_key(const std::filesystem::path& file);
Crl load_crl(const std::filesystem::path& file);

//! Writes `key` (PKCS#8 PEM) to a new file created 0600 (O_CREAT|O_EXCL): never readable by
//! others, even for a moment. Throws std::runtime_error.
void write_private_key(const std::filesystem::path& file, EVP_PKEY* key);
//! Writes `text` to `file` with `mode` through a temporary file renamed over it.
void write_public_file(const std::filesystem::path& file, const std::string& text,
                       std::filesystem::perms mode = std::filesystem::perms(0644));
std::string to_pem(X509* certificate);
std::string to_pem(X509_CRL* crl);

std::chrono::system_clock::time_point to_time_point(const ASN1_TIME* t);
//! The subject as Fast DDS 2.9.1 prints it for its grants (RFC 2253): "CN=controller-left".
std::string rfc2253_subject(X509* certificate);

}  // namespace duo::security::detail
