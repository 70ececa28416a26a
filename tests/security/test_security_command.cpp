// `duo security` (cli/src/cmd_security.cpp) as the operator runs it: what it prints and its
// exit codes (../shared/spec/cli.md: 0 done, 1 failed, 2 bad input).
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <filesystem>

#include "duo/security/roles.hpp"
#include "duo/test/process.hpp"
#include "scratch.hpp"

namespace {

namespace fs = std::filesystem;
using duo::test::Scratch;
using testing::HasSubstr;

duo::test::RunResult duo_security(const std::vector<std::string>& args) {
  std::vector<std::string> argv{duo::test::bin("duo"), "security"};
  argv.insert(argv.end(), args.begin(), args.end());
  return duo::test::run(argv, std::chrono::seconds(60));
}

int lines(const std::string& s) { return static_cast<int>(std::count(s.begin(), s.end(), '\n')); }

TEST(SecurityCommand, CreateKeystoreSaysWhatItMadeAndWhatNext) {
  Scratch s;
  const auto ks = (s / "ks").string();
  const auto r = duo_security({"create-keystore", ks});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  for (const auto& id : duo::security::standard_identities()) {
    EXPECT_THAT(r.out, HasSubstr("identity " + id + ": " + ks + "/enclaves/" + id + "\n"));
  }
  EXPECT_THAT(r.out, HasSubstr("next: copy each machine's enclaves/<identity> directories"));
  EXPECT_TRUE(fs::is_regular_file(s / "ks/private/identity_ca.key.pem"));

  const auto again = duo_security({"create-keystore", ks});
  EXPECT_EQ(again.exit_code, 2);
  EXPECT_EQ(lines(again.err), 1) << again.err;
  EXPECT_THAT(again.err,
              HasSubstr("error: duo security create-keystore: " + ks + " exists and is not empty"));
}

TEST(SecurityCommand, CreateIdentityAndCheckIt) {
  Scratch s;
  const auto ks = (s / "ks").string();
  ASSERT_EQ(duo_security({"create-keystore", ks}).exit_code, 0);

  const auto ok = duo_security({"check", ks, "planner"});
  EXPECT_EQ(ok.exit_code, 0) << ok.err;
  EXPECT_THAT(ok.out, testing::MatchesRegex("ok: planner \\(CN=planner\\), valid until "
                                            "[0-9-]+ [0-9:]+ UTC, may publish 4 topics, "
                                            "subscribe 3\n"));

  const auto exists = duo_security({"create-identity", ks, "planner"});
  EXPECT_EQ(exists.exit_code, 2);
  EXPECT_THAT(exists.err, HasSubstr("identity planner exists"));
  EXPECT_THAT(exists.err, HasSubstr("--force"));

  const auto rotated = duo_security({"create-identity", ks, "planner", "--force"});
  EXPECT_EQ(rotated.exit_code, 0) << rotated.err;
  EXPECT_THAT(rotated.out, HasSubstr("revoked"));
  EXPECT_EQ(duo_security({"check", ks, "planner"}).exit_code, 0);

  const auto spare = duo_security({"create-identity", ks, "laptop-2", "--role", "monitor"});
  EXPECT_EQ(spare.exit_code, 0) << spare.err;
  const auto spare_check = duo_security({"check", ks, "laptop-2"});
  EXPECT_THAT(spare_check.out, HasSubstr("may publish 2 topics"));

  const auto no_role = duo_security({"create-identity", ks, "laptop-3"});
  EXPECT_EQ(no_role.exit_code, 2);
  EXPECT_THAT(no_role.err, HasSubstr("'laptop-3' is not a standard identity"));
}

TEST(SecurityCommand, AnExpiredIdentityIsMadeWithAWarningAndRefusedByCheck) {
  Scratch s;
  const auto ks = (s / "ks").string();
  ASSERT_EQ(duo_security({"create-keystore", ks}).exit_code, 0);
  const auto made = duo_security(
      {"create-identity", ks, "bridge-left", "--force", "--expires", "2020-01-01T06:00:00Z"});
  EXPECT_EQ(made.exit_code, 0) << made.err;
  EXPECT_THAT(made.err, HasSubstr("in the past"));
  const auto check = duo_security({"check", ks, "bridge-left"});
  EXPECT_EQ(check.exit_code, 2);
  EXPECT_EQ(lines(check.err), 1) << check.err;
  EXPECT_THAT(check.err, HasSubstr("error: duo security check: identity bridge-left: cert.pem "
                                   "expired on 2020-01-01 06:00:00 UTC"));
}

TEST(SecurityCommand, BadInputIsOneLineAndExitTwo) {
  Scratch s;
  const auto ks = (s / "ks").string();
  ASSERT_EQ(duo_security({"create-keystore", ks}).exit_code, 0);
  for (const auto& [args, says] : std::vector<std::pair<std::vector<std::string>, std::string>>{
           {{"create-identity", ks, "monitor", "--force", "--expires", "next week"},
            "--expires takes YYYY-MM-DD or YYYY-MM-DDTHH:MM:SSZ (UTC), got 'next week'"},
           {{"create-identity", ks, "Monitor"}, "a-z"},
           {{"create-identity", ks, "spare", "--role", "pilot"}, "unknown role 'pilot'"},
           {{"create-identity", (s / "nothing").string(), "monitor"}, "not a keystore"},
           {{"check", ks, "nobody"}, "enclaves/nobody is missing (no such identity there)"},
           {{"check", ks, "No/Body"}, "a-z"},
       }) {
    const auto r = duo_security(args);
    EXPECT_EQ(r.exit_code, 2) << args[1] << " " << args[2];
    EXPECT_EQ(lines(r.err), 1) << r.err;
    EXPECT_THAT(r.err, HasSubstr(says));
  }
  EXPECT_EQ(duo_security({}).exit_code, 2);  // a subcommand is required
}

TEST(SecurityCommand, CheckRefusesAKeyOthersMayRead) {
  Scratch s;
  const auto ks = (s / "ks").string();
  ASSERT_EQ(duo_security({"create-keystore", ks}).exit_code, 0);
  fs::permissions(s / "ks/enclaves/operator/key.pem", fs::perms(0644), fs::perm_options::replace);
  const auto r = duo_security({"check", ks, "operator"});
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_THAT(r.err, HasSubstr("identity operator: "));
  EXPECT_THAT(r.err, HasSubstr("key.pem is readable by others (mode 0644)"));
}

}  // namespace
