#pragma once
// The governance and permissions documents as Fast DDS 2.9.1's access control reads them
// (accesscontrol/GovernanceParser.cpp, PermissionsParser.cpp): the parts the pre-flight needs.

#include <ctime>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace duo::security::detail {

struct Criteria {
  std::vector<std::string> topics;
  std::vector<std::string> partitions;  // none listed: the empty partition only
};
struct PermissionRule {
  bool allow{true};
  std::vector<Criteria> publish, subscribe;
};
struct GrantDocument {
  std::string name, subject_name, not_before, not_after;  // the times as written
  std::vector<PermissionRule> rules;
};
//! Every grant of a permissions document; throws std::invalid_argument "<what>" when it is not
//! one Fast DDS would parse.
std::vector<GrantDocument> parse_permissions(std::string_view xml);

struct TopicRule {
  std::string expression;
  bool read_access_control{true}, write_access_control{true};
};
//! The topic rules of the governance's first domain rule, in order; throws std::invalid_argument.
std::vector<TopicRule> parse_governance(std::string_view xml);

//! A grant's time ("%Y-%m-%dT%H:%M:%S", anything after ignored) read as UTC, or as local time
//! (std::mktime, as Fast DDS 2.9.1 reads it); nullopt when unreadable.
std::optional<std::time_t> grant_time(std::string_view text, bool local);

//! Fast DDS's subject comparison (Permissions.cpp rfc2253_string_compare): split at ',', trim
//! spaces, equal component by component.
bool same_subject(std::string_view grant_subject, std::string_view certificate_subject);

//! fnmatch(pattern, name, FNM_NOESCAPE) == 0: '*' crosses '/'.
bool topic_matches(const std::string& pattern, const std::string& name);

}  // namespace duo::security::detail
