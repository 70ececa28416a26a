#pragma once
// The machine's TetherDuo settings, /etc/duo/environment: the file every unit reads with
// EnvironmentFile=, and that the programs read themselves for what the environment does not
// say, so a laptop's `duo` needs no exports (docs/operations.md, "Which domain and DDS
// profile").

#include <map>
#include <optional>
#include <string>

namespace duo::app {

//! Where the file is, unless DUO_ENVIRONMENT_FILE names another (tests point it away).
inline constexpr const char* kMachineEnvironmentFile = "/etc/duo/environment";
inline constexpr const char* kMachineEnvironmentVariable = "DUO_ENVIRONMENT_FILE";

//! systemd EnvironmentFile lines: `KEY=VALUE`; blank lines and lines starting with # or ; are
//! ignored; whitespace around the key and an unquoted value is dropped; a value wholly in
//! "double" (backslash escapes the next character) or 'single' quotes is taken inside them.
//! As systemd, a # later in a line is part of the value. Throws std::invalid_argument naming
//! `name` and the line for a line that is none of these (systemd would skip it silently).
std::map<std::string, std::string> parse_environment_file(const std::string& text,
                                                          const std::string& name);

//! $DUO_ENVIRONMENT_FILE when set and not empty, else /etc/duo/environment.
std::string machine_environment_path();

//! `key`'s value in the machine's file; nullopt when the file does not exist or does not set
//! it. Throws std::invalid_argument when the file exists but cannot be read or parsed.
std::optional<std::string> machine_setting(const std::string& key);

}  // namespace duo::app
