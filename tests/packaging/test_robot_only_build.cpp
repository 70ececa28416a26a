// The robot-only build (-DDUO_ROBOT_ONLY=ON, docs/deploy.md): in a clean build folder, with the
// desktop libraries hidden from CMake, it configures, builds the bridge, the controller and the
// localiser and nothing else, links none of the desktop libraries, and packages tetherduo and
// tetherduo-robot.
#include <gtest/gtest.h>

#include <filesystem>
#include <regex>
#include <string>

#include "shell.hpp"

namespace fs = std::filesystem;
using namespace std::chrono_literals;
using duo::test::printed;
using duo::test::sh;

namespace {

// What a robot Pi has no need for. CMake's packages are disabled by name; pkg-config sees only
// libsystemd (a PKG_CONFIG_LIBDIR of its own), so Ipopt and cairo cannot be found either.
constexpr const char* kHiddenPackages[] = {"box2d", "GTest", "benchmark", "nlohmann_json", "PNG"};
const std::regex kDesktopLibrary("ipopt|box2d|cairo|png|gtest|gmock|benchmark|mumps|boost");

TEST(RobotOnlyBuild, BuildsAndPackagesTheRobotsProgramsWithoutTheDesktopLibraries) {
  const fs::path root = fs::path(DUO_TEST_BIN_DIR) / "robot-only";
  fs::remove_all(root);
  const fs::path build = root / "build";
  const fs::path pc = root / "pkgconfig";
  fs::create_directories(pc);
  const auto pcdir = sh("pkg-config --variable=pcfiledir libsystemd", 10s);
  ASSERT_EQ(pcdir.exit_code, 0) << printed(pcdir);
  const std::string systemd_pc = duo::test::first_line(pcdir.out) + "/libsystemd.pc";
  fs::copy_file(systemd_pc, pc / "libsystemd.pc");
  const std::map<std::string, std::string> env{{"PKG_CONFIG_LIBDIR", pc.string()},
                                               {"PKG_CONFIG_PATH", ""}};

  std::string configure = "cmake -S " + std::string(DUO_SOURCE_DIR) + " -B " + build.string() +
                          " -G Ninja -DDUO_ROBOT_ONLY=ON -DCMAKE_BUILD_TYPE=None";
  for (const char* package : kHiddenPackages) {
    configure += std::string(" -DCMAKE_DISABLE_FIND_PACKAGE_") + package + "=TRUE";
  }
  const auto configured = sh(configure, 120s, env);
  ASSERT_EQ(configured.exit_code, 0) << printed(configured);

  // One core, niced: the rest of the suite runs beside it.
  const auto built = sh("nice -n 10 cmake --build " + build.string() + " -j 1", 1500s, env);
  ASSERT_EQ(built.exit_code, 0) << printed(built);

  for (const char* program : {"duo-bridge", "duo-controller", "duo-localizer"}) {
    const fs::path exe = build / "bin" / program;
    ASSERT_TRUE(fs::exists(exe)) << exe;
    const auto needed = sh("readelf -d " + exe.string() + " | grep NEEDED", 30s);
    ASSERT_EQ(needed.exit_code, 0) << printed(needed);
    EXPECT_FALSE(std::regex_search(needed.out, kDesktopLibrary)) << program << ":\n" << needed.out;
    EXPECT_NE(needed.out.find("libfastrtps"), std::string::npos) << needed.out;
    const auto help = sh(exe.string() + " --help", 30s);
    EXPECT_EQ(help.exit_code, 0) << printed(help);
  }
  for (const char* program : {"duo", "duo-planner", "duo-sim"}) {
    EXPECT_FALSE(fs::exists(build / "bin" / program)) << program << " is not a robot's program";
  }

  const auto packaged =
      sh("nice -n 10 cmake --build " + build.string() + " --target package", 600s);
  ASSERT_EQ(packaged.exit_code, 0) << printed(packaged);
  const auto debs = sh("cd " + (build / "packages").string() + " && ls *.deb", 10s);
  const std::string arch = duo::test::first_line(sh("dpkg --print-architecture", 10s).out);
  EXPECT_EQ(debs.out, "tetherduo-robot_" DUO_PACKAGE_VERSION "_" + arch +
                          ".deb\ntetherduo_" DUO_PACKAGE_VERSION "_all.deb\n");
  fs::remove_all(root);  // a few hundred MB of objects
}

}  // namespace
