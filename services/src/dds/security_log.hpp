#pragma once
// What Fast DDS's security plugins refuse about remote participants, told in our log with the
// participant's name (private to the middleware). Fast DDS has no listener callback for a
// remote endpoint refused by access control: only its SECURITY log lines say so.

#include <string>

namespace duo::services {

class SecurityLog {
 public:
  //! Registers the log consumer (once per process).
  static void install();
  //! The name a remote participant (its GUID prefix, as Fast DDS prints it) claims, from its
  //! discovery: refusals name it. `name` "" forgets it.
  static void remember(const std::string& guid_prefix, const std::string& name);
  //! Our log line for one Fast DDS SECURITY log message, "" when it is no refusal of a remote
  //! participant or endpoint (the forms of Fast DDS 2.9.1's SecurityManager.cpp).
  static std::string describe(const std::string& message);
};

}  // namespace duo::services
