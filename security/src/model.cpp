#include "model.hpp"

#include <fnmatch.h>

#include <iomanip>
#include <sstream>
#include <stdexcept>

#include "xml.hpp"

namespace duo::security::detail {
namespace {

const XmlElement& need(const XmlElement& parent, std::string_view child) {
  const auto* e = parent.first(child);
  if (e == nullptr) {
    throw std::invalid_argument("<" + parent.name + "> has no <" + std::string(child) + ">");
  }
  return *e;
}

Criteria criteria_of(const XmlElement& e) {
  Criteria c;
  if (const auto* topics = e.first("topics")) {
    for (const auto* t : topics->all("topic")) c.topics.push_back(t->text);
  }
  if (const auto* partitions = e.first("partitions")) {
    for (const auto* p : partitions->all("partition")) c.partitions.push_back(p->text);
  }
  if (c.partitions.empty()) c.partitions.emplace_back();
  return c;
}

bool boolean(const XmlElement& rule, std::string_view child) {
  const auto& e = need(rule, child);
  if (e.text == "true" || e.text == "1") return true;
  if (e.text == "false" || e.text == "0") return false;
  throw std::invalid_argument("<" + std::string(child) + "> is neither true nor false");
}

std::string trim(std::string_view s) {
  const auto b = s.find_first_not_of(' ');
  if (b == std::string_view::npos) return {};
  const auto e = s.find_last_not_of(' ');
  return std::string(s.substr(b, e - b + 1));
}

std::vector<std::string> components(std::string_view s) {
  std::vector<std::string> out;
  std::size_t start = 0;
  for (;;) {
    const auto comma = s.find(',', start);
    out.push_back(trim(s.substr(start, comma - start)));
    if (comma == std::string_view::npos) return out;
    start = comma + 1;
  }
}

}  // namespace

std::vector<GrantDocument> parse_permissions(std::string_view xml) {
  const auto root = parse_xml(xml);
  if (root.name != "dds") throw std::invalid_argument("the root element is not <dds>");
  std::vector<GrantDocument> grants;
  for (const auto* g : need(root, "permissions").all("grant")) {
    GrantDocument grant;
    grant.name = g->attributes.count("name") ? g->attributes.at("name") : "";
    grant.subject_name = need(*g, "subject_name").text;
    const auto& validity = need(*g, "validity");
    grant.not_before = need(validity, "not_before").text;
    grant.not_after = need(validity, "not_after").text;
    for (const auto& r : g->children) {
      if (r.name != "allow_rule" && r.name != "deny_rule") continue;
      PermissionRule rule;
      rule.allow = r.name == "allow_rule";
      for (const auto* p : r.all("publish")) rule.publish.push_back(criteria_of(*p));
      for (const auto* s : r.all("subscribe")) rule.subscribe.push_back(criteria_of(*s));
      grant.rules.push_back(std::move(rule));
    }
    grants.push_back(std::move(grant));
  }
  return grants;
}

std::vector<TopicRule> parse_governance(std::string_view xml) {
  const auto root = parse_xml(xml);
  if (root.name != "dds") throw std::invalid_argument("the root element is not <dds>");
  const auto& domain_rule = need(need(root, "domain_access_rules"), "domain_rule");
  std::vector<TopicRule> rules;
  for (const auto* t : need(domain_rule, "topic_access_rules").all("topic_rule")) {
    rules.push_back({need(*t, "topic_expression").text, boolean(*t, "enable_read_access_control"),
                     boolean(*t, "enable_write_access_control")});
  }
  return rules;
}

std::optional<std::time_t> grant_time(std::string_view text, bool local) {
  std::tm tm{};
  std::istringstream in{std::string(text)};
  in >> std::get_time(&tm, "%Y-%m-%dT%H:%M:%S");
  if (in.fail()) return std::nullopt;
  if (local) {
    tm.tm_isdst = 0;  // as Fast DDS leaves it (memset)
    return std::mktime(&tm);
  }
  return timegm(&tm);
}

bool same_subject(std::string_view grant_subject, std::string_view certificate_subject) {
  return components(grant_subject) == components(certificate_subject);
}

bool topic_matches(const std::string& pattern, const std::string& name) {
  return ::fnmatch(pattern.c_str(), name.c_str(), FNM_NOESCAPE) == 0;
}

}  // namespace duo::security::detail
