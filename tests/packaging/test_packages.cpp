// The Debian packages of `cmake --build build --target package` (docs/deploy.md), made afresh
// from this build into a scratch folder by packaging.MakePackages: each holds what its role needs
// and nothing another holds, marks every file under /etc a conffile, depends on tetherduo of the
// same version, passes lintian without errors, and its units verify against a root the packages
// were unpacked into.
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <map>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include "shell.hpp"

namespace fs = std::filesystem;
using namespace std::chrono_literals;
using duo::test::first_line;
using duo::test::printed;
using duo::test::sh;

namespace {

struct Expected {
  std::string package;
  std::vector<std::string> files;  // some of what it must hold, as dpkg-deb -c lists them
  bool has_scripts;
};

const std::vector<Expected> kPackages = {
    {"tetherduo",
     {"./etc/duo/robot.yaml", "./etc/duo/environment", "./etc/duo/dds/lan.xml",
      "./etc/duo/dds/discovery-client.xml", "./etc/duo/dds/discovery-super-client.xml",
      "./usr/lib/sysctl.d/90-tetherduo.conf", "./usr/share/doc/tetherduo/deploy.md",
      "./usr/share/doc/tetherduo/copyright"},
     true},
    {"tetherduo-robot",
     {"./usr/bin/duo-bridge", "./usr/bin/duo-controller", "./usr/bin/duo-localizer",
      "./lib/systemd/system/duo-bridge@.service", "./lib/systemd/system/duo-controller@.service",
      "./lib/systemd/system/duo-localizer@.service", "./lib/systemd/system/duo-robot@.target",
      "./lib/udev/rules.d/99-duo-wheels.rules", "./lib/udev/rules.d/99-duo-lidar.rules",
      "./etc/duo/duo-bridge.yaml", "./etc/duo/duo-controller.yaml", "./etc/duo/duo-localizer.yaml",
      "./usr/share/doc/tetherduo-robot/copyright"},
     true},
    {"tetherduo-planner",
     {"./usr/bin/duo-planner", "./lib/systemd/system/duo-planner.service",
      "./lib/systemd/system/duo-discovery.service", "./etc/duo/duo-planner.yaml",
      "./usr/lib/tetherduo-planner/libpardiso.so", "./usr/share/doc/tetherduo-planner/copyright"},
     true},
    {"tetherduo-tools",
     {"./usr/bin/duo", "./usr/bin/duo-sim", "./etc/duo/duo-sim.yaml",
      "./usr/share/tetherduo/scenarios/lab-8.yaml", "./usr/lib/tetherduo-tools/libpardiso.so",
      "./usr/share/doc/tetherduo-tools/copyright"},
     false},
};

std::vector<std::string> lines(const std::string& text) {
  std::vector<std::string> out;
  std::istringstream in(text);
  for (std::string line; std::getline(in, line);) {
    if (!line.empty()) out.push_back(line);
  }
  return out;
}

// The packages, made by the test packaging.MakePackages (tests/packaging/CMakeLists.txt).
class Packages : public ::testing::Test {
 protected:
  static fs::path deb(const std::string& package) {
    const std::string arch =
        package == "tetherduo" ? "all" : first_line(sh("dpkg --print-architecture", 10s).out);
    return fs::path(DUO_PACKAGES_DIR) / (package + "_" DUO_PACKAGE_VERSION "_" + arch + ".deb");
  }

  // Unpacks the package into `root` (over what is there), as dpkg would install its files.
  static void unpack(const std::string& package, const fs::path& root) {
    const auto unpacked = sh("dpkg-deb -x " + deb(package).string() + " " + root.string(), 60s);
    ASSERT_EQ(unpacked.exit_code, 0) << printed(unpacked);
  }

  // The paths of a package's files and symlinks (not its folders), as ./path.
  static std::vector<std::string> contents(const std::string& package) {
    const auto listed =
        sh("dpkg-deb --fsys-tarfile " + deb(package).string() + " | tar -t | grep -v '/$'", 60s);
    EXPECT_EQ(listed.exit_code, 0) << printed(listed);
    return lines(listed.out);
  }

  static std::string field(const std::string& package, const std::string& name) {
    return first_line(sh("dpkg-deb -f " + deb(package).string() + " " + name, 30s).out);
  }

  static std::string control_file(const std::string& package, const std::string& name) {
    return sh("dpkg-deb --ctrl-tarfile " + deb(package).string() + " | tar -xO ./" + name, 30s).out;
  }
};

TEST_F(Packages, EachHoldsWhatItsRoleNeeds) {
  for (const auto& expected : kPackages) {
    SCOPED_TRACE(expected.package);
    ASSERT_TRUE(fs::exists(deb(expected.package))) << deb(expected.package);
    EXPECT_EQ(field(expected.package, "Package"), expected.package);
    EXPECT_EQ(field(expected.package, "Version"), DUO_PACKAGE_VERSION);
    EXPECT_EQ(field(expected.package, "Description").rfind("tethered robot duo: ", 0), 0u)
        << "the summary line is the package's own: " << field(expected.package, "Description");
    const auto files = contents(expected.package);
    for (const auto& file : expected.files) {
      EXPECT_NE(std::find(files.begin(), files.end(), file), files.end()) << "missing " << file;
    }
  }
}

TEST_F(Packages, NoFileIsInTwoPackages) {
  std::map<std::string, std::string> owner;
  for (const auto& expected : kPackages) {
    for (const auto& file : contents(expected.package)) {
      const auto [it, fresh] = owner.emplace(file, expected.package);
      EXPECT_TRUE(fresh) << file << " is in " << it->second << " and " << expected.package;
    }
  }
}

TEST_F(Packages, EveryFileUnderEtcIsAConffile) {
  for (const auto& expected : kPackages) {
    SCOPED_TRACE(expected.package);
    std::set<std::string> in_etc;
    for (const auto& file : contents(expected.package)) {
      if (file.rfind("./etc/", 0) == 0) in_etc.insert(file.substr(1));
    }
    const auto conffiles = lines(control_file(expected.package, "conffiles"));
    EXPECT_EQ(std::set<std::string>(conffiles.begin(), conffiles.end()), in_etc);
  }
}

TEST_F(Packages, RolesDependOnTheSharedPackageOfTheirVersion) {
  for (const auto& expected : kPackages) {
    if (expected.package == "tetherduo") continue;
    SCOPED_TRACE(expected.package);
    const std::string depends = field(expected.package, "Depends");
    EXPECT_NE(depends.find("tetherduo (= " DUO_PACKAGE_VERSION ")"), std::string::npos) << depends;
  }
  EXPECT_NE(field("tetherduo-robot", "Depends").find("libfastrtps"), std::string::npos)
      << "dpkg-shlibdeps found the programs' libraries";
  EXPECT_EQ(field("tetherduo", "Architecture"), "all");
}

// The robot's postinst makes the units' user, in dialout for the serial ports, and enables
// nothing: a robot that drives after `apt install` would be a surprise.
TEST_F(Packages, MaintainerScriptsMakeTheUserAndEnableNothing) {
  for (const auto& expected : kPackages) {
    if (!expected.has_scripts) continue;
    SCOPED_TRACE(expected.package);
    const std::string postinst = control_file(expected.package, "postinst");
    ASSERT_FALSE(postinst.empty());
    for (const auto& line : lines(postinst)) {
      if (line.find_first_not_of(' ') != std::string::npos &&
          line[line.find_first_not_of(' ')] == '#')
        continue;  // a comment may tell the admin what to enable
      EXPECT_EQ(line.find("systemctl enable"), std::string::npos) << line;
      EXPECT_EQ(line.find("systemctl start"), std::string::npos) << line;
      EXPECT_EQ(line.find("--now"), std::string::npos) << line;
    }
    const auto syntax = sh("dpkg-deb --ctrl-tarfile " + deb(expected.package).string() +
                               " | tar -xO ./postinst | sh -n",
                           30s);
    EXPECT_EQ(syntax.exit_code, 0) << printed(syntax);
  }
  const std::string robot = control_file("tetherduo-robot", "postinst");
  EXPECT_NE(robot.find("adduser --quiet --system --group"), std::string::npos);
  EXPECT_NE(robot.find("adduser --quiet duo dialout"), std::string::npos);
}

TEST_F(Packages, LintianFindsNoErrors) {
  if (!duo::test::have("lintian"))
    GTEST_SKIP() << "lintian is not installed (scripts/install-deps)";
  for (const auto& expected : kPackages) {
    SCOPED_TRACE(expected.package);
    const auto report =
        sh("lintian --no-tag-display-limit " + deb(expected.package).string(), 300s);
    for (const auto& line : lines(report.out)) {
      EXPECT_NE(line.rfind("E: ", 0), 0u) << line;
    }
  }
}

// Unpacked into one root, as dpkg would install them, every unit verifies: its programs are
// there, its dependencies exist, its settings parse.
TEST_F(Packages, UnitsVerifyInTheUnpackedRoot) {
  if (!duo::test::have("systemd-analyze")) GTEST_SKIP() << "systemd-analyze is not installed";
  const fs::path root = fs::path(DUO_TEST_BIN_DIR) / "packages-root";
  fs::remove_all(root);
  for (const auto& expected : kPackages) {
    ASSERT_NO_FATAL_FAILURE(unpack(expected.package, root));
  }
  // What the machine itself has: the units ours are ordered against (sysinit.target, ...),
  // and the discovery server from fastdds-tools, a dependency dpkg would install.
  std::vector<std::string> ours;
  for (const auto& entry : fs::directory_iterator(root / "lib/systemd/system")) {
    ours.push_back(entry.path().filename().string());
  }
  for (const char* host : {"/usr/lib/systemd/system", "/lib/systemd/system"}) {
    std::error_code ec;
    fs::copy(host, root / "lib/systemd/system",
             fs::copy_options::recursive | fs::copy_options::copy_symlinks |
                 fs::copy_options::skip_existing,
             ec);
  }
  fs::create_directories(root / "usr/bin");
  const auto server = sh("command -v fast-discovery-server", 10s);
  if (server.exit_code == 0)
    fs::copy_file(first_line(server.out), root / "usr/bin/fast-discovery-server");
  std::vector<std::string> units;
  for (std::string name : ours) {
    const auto at = name.find("@.");
    if (at != std::string::npos) name.insert(at + 1, "left");  // a template needs an instance
    units.push_back(name);
  }
  ASSERT_GE(units.size(), 6u);
  for (const auto& unit : units) {
    SCOPED_TRACE(unit);
    if (unit == "duo-discovery.service" && server.exit_code != 0) continue;
    const auto verified = sh("systemd-analyze verify --root=" + root.string() + " " + unit, 60s);
    EXPECT_EQ(verified.exit_code, 0) << printed(verified);
    EXPECT_EQ(verified.err, "") << printed(verified);
  }
}

// `duo demo scenarios/lab-8.yaml` from the package finds the scenarios the package installs
// (cli/src/demo/environment.cpp): the refusal of a missing one names where it looked.
TEST_F(Packages, InstalledDuoLooksForScenariosWhereThePackagePutsThem) {
  const fs::path root = fs::path(DUO_TEST_BIN_DIR) / "packages-tools";
  fs::remove_all(root);
  ASSERT_NO_FATAL_FAILURE(unpack("tetherduo-tools", root));
  ASSERT_TRUE(fs::exists(root / "usr/share/tetherduo/scenarios/lab-8.yaml"));
  const auto refused =
      sh("cd / && " + (root / "usr/bin/duo").string() + " demo scenarios/none.yaml", 30s);
  EXPECT_EQ(refused.exit_code, 2) << printed(refused);
  EXPECT_NE(refused.err.find((root / "usr/share/tetherduo/scenarios/none.yaml").string()),
            std::string::npos)
      << printed(refused);
}

// The planner's linear solver (docs/planner.md, "The linear solver") comes with the package
// and is the one the installed duo loads: its RUNPATH is relative to the program, so the
// unpacked copy finds the unpacked library, not the build tree's, and plans with it.
TEST_F(Packages, InstalledDuoPlansWithThePackagesOwnLinearSolver) {
  const fs::path root = fs::path(DUO_TEST_BIN_DIR) / "packages-tools-plan";
  fs::remove_all(root);
  ASSERT_NO_FATAL_FAILURE(unpack("tetherduo-tools", root));
  const fs::path duo = root / "usr/bin/duo";
  const auto linked = sh("ldd " + duo.string(), 30s);
  ASSERT_EQ(linked.exit_code, 0) << printed(linked);
  // ldd prints the path as the RUNPATH builds it: <root>/usr/bin/../lib/tetherduo-tools/.
  const std::string line = linked.out.substr(linked.out.find("libpardiso.so =>"));
  const std::string resolved = line.substr(0, line.find('\n'));
  EXPECT_NE(resolved.find(root.string()), std::string::npos) << printed(linked);
  EXPECT_NE(resolved.find("lib/tetherduo-tools/libpardiso.so"), std::string::npos)
      << printed(linked);
  const fs::path plan = root / "open-3.json";
  const auto planned =
      sh(duo.string() + " plan " + (root / "usr/share/tetherduo/scenarios/open-3.yaml").string() +
             " --out " + plan.string(),
         60s);
  EXPECT_EQ(planned.exit_code, 0) << printed(planned);
  EXPECT_TRUE(fs::exists(plan));
}

}  // namespace
