// Two real processes on one domain exchange messages.
#include <gtest/gtest.h>
#include <sys/socket.h>
#include <sys/un.h>
#include <unistd.h>

#include <csignal>

#include "duo/test/domain.hpp"
#include "duo/test/process.hpp"
#include "duo/test/wait.hpp"

namespace {
using namespace std::chrono_literals;

TEST(TwoProcesses, TalkerAndListenerExchangeEveryMessage) {
  duo::test::DomainLease domain;
  const std::string d = std::to_string(domain.id());
  duo::test::Process listener(
      {duo::test::bin("duo-example-listener"), "--domain", d, "--count", "50", "--timeout", "30"});
  duo::test::Process talker(
      {duo::test::bin("duo-example-talker"), "--domain", d, "--count", "50", "--rate", "200"});
  const auto code = listener.wait(40s);
  ASSERT_TRUE(code.has_value()) << "listener still running";
  EXPECT_EQ(*code, 0) << listener.err();
  const std::string out = listener.out();
  EXPECT_NE(out.find("seq 0 "), std::string::npos);
  EXPECT_NE(out.find("seq 49 "), std::string::npos);
  EXPECT_EQ(talker.wait(10s), std::optional<int>(0)) << talker.err();
}

TEST(TwoProcesses, TheDeploymentDdsProfileLoadsAndTalks) {
  duo::test::DomainLease domain;
  const std::string d = std::to_string(domain.id());
  const std::string lan = std::string(DUO_SOURCE_DIR) + "/deploy/dds/lan.xml";
  const std::map<std::string, std::string> env = {{"DUO_DDS_PROFILE", lan}};
  duo::test::Process listener(
      {duo::test::bin("duo-example-listener"), "--domain", d, "--count", "20", "--timeout", "30"},
      env);
  duo::test::Process talker(
      {duo::test::bin("duo-example-talker"), "--domain", d, "--count", "20", "--rate", "200"}, env);
  EXPECT_EQ(listener.wait(40s), std::optional<int>(0)) << listener.err();
  EXPECT_NE(listener.err().find("DDS profile: " + lan + " (from DUO_DDS_PROFILE)"),
            std::string::npos)
      << listener.err();
  // Fast DDS reports a bad profile as XMLPARSER errors (on stderr: docs/middleware.md).
  EXPECT_EQ(listener.err().find("XMLPARSER"), std::string::npos) << listener.err();
  EXPECT_EQ(talker.wait(10s), std::optional<int>(0)) << talker.out();
}

TEST(TwoProcesses, ProgramsAnswerHelpAndVersionAndRefuseBadDomains) {
  for (const char* prog : {"duo-example-talker", "duo-example-listener"}) {
    auto help = duo::test::run({duo::test::bin(prog), "--help"}, 10s);
    EXPECT_EQ(help.exit_code, 0);
    EXPECT_NE(help.out.find("--domain"), std::string::npos);
    auto version = duo::test::run({duo::test::bin(prog), "--version"}, 10s);
    EXPECT_EQ(version.exit_code, 0);
    EXPECT_NE(version.out.find("tetherduo"), std::string::npos);
    auto bad = duo::test::run({duo::test::bin(prog), "--domain", "999"}, 10s);
    EXPECT_EQ(bad.exit_code, 2);
    EXPECT_NE(bad.err.find("--domain"), std::string::npos) << bad.err;
    auto env =
        duo::test::run({duo::test::bin(prog), "--count", "1"}, 10s, {{"DUO_DOMAIN_ID", "banana"}});
    EXPECT_EQ(env.exit_code, 2);
    EXPECT_NE(env.err.find("DUO_DOMAIN_ID"), std::string::npos) << env.err;
  }
}

// A fake systemd notify socket: what a program sends with sd_notify arrives here.
class NotifySocket {
 public:
  NotifySocket() {
    path_ = "/tmp/duo-notify-" + std::to_string(::getpid()) + ".sock";
    ::unlink(path_.c_str());
    fd_ = ::socket(AF_UNIX, SOCK_DGRAM | SOCK_CLOEXEC | SOCK_NONBLOCK, 0);
    sockaddr_un addr{};
    addr.sun_family = AF_UNIX;
    std::snprintf(addr.sun_path, sizeof(addr.sun_path), "%s", path_.c_str());
    if (::bind(fd_, reinterpret_cast<sockaddr*>(&addr), sizeof(addr)) != 0) fd_ = -1;
  }
  ~NotifySocket() {
    if (fd_ >= 0) ::close(fd_);
    ::unlink(path_.c_str());
  }
  const std::string& path() const { return path_; }
  //! Everything received so far, concatenated.
  const std::string& drain() {
    char buf[512];
    ssize_t n;
    while (fd_ >= 0 && (n = ::recv(fd_, buf, sizeof(buf), 0)) > 0) got_.append(buf, n).append("\n");
    return got_;
  }

 private:
  std::string path_;
  std::string got_;
  int fd_{-1};
};

TEST(Lifecycle, NotifiesSystemdAndStopsCleanlyOnSigterm) {
  duo::test::DomainLease domain;
  NotifySocket notify;
  duo::test::Process talker({duo::test::bin("duo-example-talker"), "--domain",
                             std::to_string(domain.id()), "--count", "0"},
                            {{"NOTIFY_SOCKET", notify.path()}});
  ASSERT_TRUE(duo::test::wait_until(
      [&] { return notify.drain().find("READY=1") != std::string::npos; }, 10s))
      << talker.err();
  talker.signal(SIGTERM);
  EXPECT_EQ(talker.wait(10s), std::optional<int>(0)) << talker.err();
  EXPECT_NE(notify.drain().find("STOPPING=1"), std::string::npos);
}

}  // namespace
