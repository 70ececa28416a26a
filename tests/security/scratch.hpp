#pragma once
// What the security tests share: a scratch directory each, and OpenSSL's command line.

#include <filesystem>
#include <string>
#include <vector>

namespace duo::test {

//! A new empty directory under the system's temp dir, removed (with everything in it) at the end.
class Scratch {
 public:
  Scratch();
  ~Scratch();
  Scratch(const Scratch&) = delete;
  Scratch& operator=(const Scratch&) = delete;
  const std::filesystem::path& path() const { return dir_; }
  std::filesystem::path operator/(const std::string& name) const { return dir_ / name; }

 private:
  std::filesystem::path dir_;
};

//! `openssl ARGS...`: its exit code and stdout+stderr.
struct OpensslResult {
  int exit_code{-1};
  std::string output;
};
OpensslResult openssl(const std::vector<std::string>& args);

std::string read_file(const std::filesystem::path& file);
void write_file(const std::filesystem::path& file, const std::string& text);
//! The file's permission bits (0600).
unsigned mode_of(const std::filesystem::path& file);

}  // namespace duo::test
