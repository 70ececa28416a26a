#include "test_keystores.hpp"

#include <unistd.h>

#include <stdexcept>

#include "duo/test/process.hpp"
#include "scratch.hpp"

namespace duo::test {
namespace {

namespace fs = std::filesystem;
using namespace std::chrono_literals;

void must(const std::vector<std::string>& argv) {
  const RunResult r = run(argv, 60s);
  if (r.exit_code != 0) {
    std::string cmd;
    for (const auto& a : argv) cmd += a + " ";
    throw std::runtime_error(cmd + "failed (" + std::to_string(r.exit_code) + "): " + r.err);
  }
}

// A copy of `from`'s enclave `name` as the only identity of a new keystore folder `to`.
fs::path copy_enclave(const fs::path& from, const fs::path& to, const std::string& name) {
  const fs::path dir = to / "enclaves" / name;
  fs::create_directories(dir);
  fs::permissions(to, fs::perms::owner_all);
  fs::copy(from / "enclaves" / name, dir,
           fs::copy_options::overwrite_existing | fs::copy_options::recursive);
  return dir;
}

TestKeystores make() {
  TestKeystores k;
  const fs::path root =
      fs::temp_directory_path() / ("duo-security-test-" + std::to_string(::getpid()));
  fs::remove_all(root);
  fs::create_directories(root);
  k.ours = root / "ours";
  k.theirs = root / "theirs";
  must({bin("duo"), "security", "create-keystore", k.ours.string()});
  must({bin("duo"), "security", "create-keystore", k.theirs.string()});

  // The forger: our monitor's identity, and permissions of its own making.
  must({bin("duo"), "security", "create-identity", k.theirs.string(), "monitor", "--role",
        "controller-left", "--force"});
  k.forged = root / "forged";
  const fs::path forged = copy_enclave(k.ours, k.forged, "monitor");
  for (const char* f : {"permissions_ca.cert.pem", "governance.p7s", "permissions.p7s"}) {
    fs::copy_file(k.theirs / "enclaves" / "monitor" / f, forged / f,
                  fs::copy_options::overwrite_existing);
  }

  // Our monitor, granted wheel torque and poses on another domain only (signed by our CA).
  k.other_domain = 5;  // below every test domain (domain.hpp)
  k.other_domain_grant = root / "other-domain";
  const fs::path grant = copy_enclave(k.ours, k.other_domain_grant, "monitor");
  std::string xml = read_file(grant / "permissions.xml");
  const std::string extra = "<allow_rule><domains><id>" + std::to_string(k.other_domain) +
                            "</id></domains><publish><topics>"
                            "<topic>rt/duo/left/wheel_torque</topic><topic>rt/duo/left/pose</topic>"
                            "</topics></publish></allow_rule>";
  const auto end_of_rule = xml.find("</allow_rule>");
  if (end_of_rule == std::string::npos) throw std::runtime_error("no allow_rule in permissions");
  xml.insert(end_of_rule + std::string("</allow_rule>").size(), extra);
  write_file(grant / "permissions.xml", xml);
  must({"/usr/bin/openssl", "smime", "-sign", "-text", "-in", (grant / "permissions.xml").string(),
        "-out", (grant / "permissions.p7s").string(), "-signer",
        (k.ours / "public" / "permissions_ca.cert.pem").string(), "-inkey",
        (k.ours / "private" / "permissions_ca.key.pem").string()});
  return k;
}

}  // namespace

const TestKeystores& test_keystores() {
  static const TestKeystores k = make();
  return k;
}

}  // namespace duo::test
