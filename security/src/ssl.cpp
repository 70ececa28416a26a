#include "ssl.hpp"

#include <fcntl.h>
#include <openssl/err.h>
#include <openssl/pem.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <fstream>
#include <sstream>
#include <stdexcept>

#include "duo/common/input.hpp"

namespace duo::security::detail {
namespace fs = std::filesystem;

std::string openssl_error(const std::string& fallback) {
  const unsigned long first = ERR_get_error();
  ERR_clear_error();
  if (first == 0) return fallback;
  const char* reason = ERR_reason_error_string(first);
  return reason != nullptr ? reason : fallback;
}

std::string read_text(const fs::path& file) {
  std::error_code ec;
  if (!fs::exists(file, ec)) {
    throw std::invalid_argument(input::printable_path(file) + " is missing");
  }
  std::ifstream in(file, std::ios::binary);
  if (!in) throw std::invalid_argument(input::printable_path(file) + " cannot be read");
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

namespace {
Bio memory_of(const std::string& text) {
  Bio bio(BIO_new_mem_buf(text.data(), static_cast<int>(text.size())));
  if (!bio) throw std::runtime_error("out of memory");
  return bio;
}
}  // namespace

Certificate load_certificate(const fs::path& file) {
  const auto text = read_text(file);
  Certificate c(PEM_read_bio_X509(memory_of(text).get(), nullptr, nullptr, nullptr));
  ERR_clear_error();
  if (!c) throw std::invalid_argument(input::printable_path(file) + " is not a PEM certificate");
  return c;
}

Key load_private_key(const fs::path& file) {
  const auto text = read_text(file);
  Key k(PEM_read_bio_PrivateKey(memory_of(text).get(), nullptr, nullptr, nullptr));
  ERR_clear_error();
  if (!k) {
    throw std::invalid_argument(input::printable_path(file) +
                                " is not an unencrypted PEM private key");
  }
  return k;
}

Crl load_crl(const fs::path& file) {
  const auto text = read_text(file);
  Crl c(PEM_read_bio_X509_CRL(memory_of(text).get(), nullptr, nullptr, nullptr));
  ERR_clear_error();
  if (!c) throw std::invalid_argument(input::printable_path(file) + " is not a PEM CRL");
  return c;
}

void write_private_key(const fs::path& file, EVP_PKEY* key) {
  const int fd = ::open(file.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_CLOEXEC, 0600);
  if (fd < 0) {
    throw std::runtime_error("cannot create " + input::printable_path(file) + ": " +
                             std::strerror(errno));
  }
  // umask may have cleared bits of 0600, never added any; fchmod makes it exactly 0600.
  ::fchmod(fd, 0600);
  Bio bio(BIO_new_fd(fd, BIO_CLOSE));
  if (!bio) {
    ::close(fd);
    throw std::runtime_error("out of memory");
  }
  if (PEM_write_bio_PrivateKey(bio.get(), key, nullptr, nullptr, 0, nullptr, nullptr) != 1 ||
      BIO_flush(bio.get()) != 1) {
    throw std::runtime_error("cannot write " + input::printable_path(file) + ": " +
                             openssl_error());
  }
}

void write_public_file(const fs::path& file, const std::string& text, fs::perms mode) {
  const fs::path tmp = file.string() + ".tmp";
  fs::remove(tmp);
  {
    std::ofstream out(tmp, std::ios::binary | std::ios::trunc);
    out << text;
    out.flush();
    if (!out) throw std::runtime_error("cannot write " + input::printable_path(tmp));
  }
  fs::permissions(tmp, mode, fs::perm_options::replace);
  fs::rename(tmp, file);
}

std::string to_pem(X509* certificate) {
  Bio bio(BIO_new(BIO_s_mem()));
  if (!bio || PEM_write_bio_X509(bio.get(), certificate) != 1) {
    throw std::runtime_error(openssl_error());
  }
  char* data = nullptr;
  const long n = BIO_get_mem_data(bio.get(), &data);
  return std::string(data, static_cast<std::size_t>(n));
}

std::string to_pem(X509_CRL* crl) {
  Bio bio(BIO_new(BIO_s_mem()));
  if (!bio || PEM_write_bio_X509_CRL(bio.get(), crl) != 1) {
    throw std::runtime_error(openssl_error());
  }
  char* data = nullptr;
  const long n = BIO_get_mem_data(bio.get(), &data);
  return std::string(data, static_cast<std::size_t>(n));
}

std::chrono::system_clock::time_point to_time_point(const ASN1_TIME* t) {
  struct tm tm {};
  if (ASN1_TIME_to_tm(t, &tm) != 1) return {};
  return std::chrono::system_clock::from_time_t(timegm(&tm));
}

std::string rfc2253_subject(X509* certificate) {
  Bio bio(BIO_new(BIO_s_mem()));
  // PKIDH.cpp (v2.9.1) prints the subject its grants are compared with exactly so.
  X509_NAME_print_ex(bio.get(), X509_get_subject_name(certificate), 0,
                     XN_FLAG_RFC2253 & ~ASN1_STRFLGS_ESC_MSB);
  char* data = nullptr;
  const long n = BIO_get_mem_data(bio.get(), &data);
  return std::string(data, static_cast<std::size_t>(n));
}

}  // namespace duo::security::detail
