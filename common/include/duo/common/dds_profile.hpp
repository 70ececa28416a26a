#pragma once
// Which Fast DDS XML profile a process uses (deploy/dds/: lan.xml, discovery-client.xml,
// discovery-super-client.xml), chosen here without DDS; the middleware loads it before its
// first participant (services/src/dds/dds_profile.cpp).

#include <optional>
#include <string>

namespace duo::app {

struct DdsProfile {
  std::string path;
  std::string source;  // where it was named: "--dds-profile", "DUO_DDS_PROFILE" or the file
};

//! `flag` (--dds-profile), else $DUO_DDS_PROFILE, else the DUO_DDS_PROFILE line of the
//! machine's environment file (machine_environment.hpp), else none: Fast DDS's built-in
//! defaults. An empty value counts as unset. Throws std::invalid_argument when the machine's
//! file exists but cannot be read or parsed. Does not look at the profile file itself.
std::optional<DdsProfile> resolve_dds_profile(const std::optional<std::string>& flag);

//! The process's profile, set once by app::run after parsing (and read by the middleware when
//! it creates a participant); none until then.
void set_dds_profile(std::optional<DdsProfile> profile);
std::optional<DdsProfile> dds_profile();

//! "PATH (from SOURCE)", or "none (Fast DDS's defaults)", for log lines and --print-config.
std::string describe(const std::optional<DdsProfile>& profile);

}  // namespace duo::app
