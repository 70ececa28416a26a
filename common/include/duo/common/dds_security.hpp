#pragma once
// Whether a process runs under DDS Security, with which keystore and identity (docs/security.md),
// chosen here without DDS; the middleware checks the identity and sets Fast DDS's security
// plugins on every participant it creates (services/src/dds/participant_security.cpp).

#include <optional>
#include <string>

namespace duo::app {

//! The value of --security or DUO_SECURITY that turns security off explicitly (over the
//! machine's file, say, for a simulation on a laptop whose file turns it on).
inline constexpr const char* kSecurityOff = "off";

struct DdsSecurity {
  std::string keystore;  // the keystore's folder: its enclaves/<identity>/ holds the identity
  std::string identity;  // e.g. "bridge-left"; "" until the program's role names it
  std::string source;    // where the keystore was named: "--security", "DUO_SECURITY" or the file
};

//! `flag` (--security), else $DUO_SECURITY, else the DUO_SECURITY line of the machine's
//! environment file (machine_environment.hpp), else none: security off. An empty value counts
//! as unset; "off" is off whatever comes later. `identity` (--identity) is kept as given ("" =
//! the program's role, set_default_identity). Throws std::invalid_argument when the machine's
//! file exists but cannot be read or parsed. Does not look at the keystore itself.
std::optional<DdsSecurity> resolve_dds_security(const std::optional<std::string>& flag,
                                                const std::string& identity);

//! The process's setting, set once by app::run after parsing; none until then.
void set_dds_security(std::optional<DdsSecurity> security);
//! The identity a program uses when --identity does not name one: its role ("bridge-left",
//! "controller-right", "planner", "operator", ...), set by the program once it knows it.
void set_default_identity(const std::string& identity);
//! The process's setting with its identity: --identity's, else the program's role's ("" when
//! the program has none and --identity was not given: the middleware refuses that).
std::optional<DdsSecurity> dds_security();

//! "identity NAME from KEYSTORE (from SOURCE)", or "off", for log lines and --print-config.
std::string describe_security(const std::optional<DdsSecurity>& security);

}  // namespace duo::app
