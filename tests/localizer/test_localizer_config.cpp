// The localiser's settings: the deployed file, the refusals.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <fstream>
#include <iterator>
#include <string>

#include "duo/common/config.hpp"
#include "duo/localizer/localizer_config.hpp"

namespace {

using duo::localizer::LocalizerConfig;
using ::testing::HasSubstr;

std::string refusal(const std::string& yaml) {
  try {
    duo::config::read_text<LocalizerConfig>(yaml, "test.yaml", "localizer");
  } catch (const duo::config::ConfigError& e) {
    return e.what();
  }
  return "";
}

TEST(LocalizerConfig, TheDeployedFileIsTheDefaultsAndHoldsNoRobotNumbers) {
  const std::string file = std::string(DUO_SOURCE_DIR) + "/deploy/config/duo-localizer.yaml";
  const auto c = duo::config::read_file<LocalizerConfig>(file, "localizer");
  EXPECT_EQ(duo::config::to_yaml(c, "localizer"),
            duo::config::to_yaml(LocalizerConfig{}, "localizer"));
  std::ifstream in(file);
  const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  for (const char* key : {"scanner:", "radius:", "wheel_radius", "yaw:"}) {
    EXPECT_EQ(text.find(key), std::string::npos) << key << " belongs to the robot description";
  }
}

TEST(LocalizerConfig, RefusesAnUnknownKeyAndAValueOutsideItsRule) {
  EXPECT_THAT(
      refusal("localizer: {tracking: {min_qualty: 0.5}}"),
      HasSubstr("localizer.tracking.min_qualty: unknown key (did you mean 'min_quality'?)"));
  EXPECT_THAT(refusal("localizer: {tracking: {lost_after: 0}}"),
              HasSubstr("localizer.tracking.lost_after: must be in (0, 10] s, got 0"));
  EXPECT_THAT(refusal("localizer: {tracking: {min_quality: 0.9, start_quality: 0.8}}"),
              HasSubstr("start_quality: must be at least min_quality"));
  EXPECT_THAT(refusal("localizer: {robot: middle}"), HasSubstr("localizer.robot"));
  EXPECT_EQ(refusal("localizer: {filter: {blend_time: 0.1}}"), "");
}

}  // namespace
