#pragma once
// Just enough XML for the governance and permissions documents (elements, attributes, text,
// comments, CDATA, the five predefined entities and numeric ones): the library reads back what
// Fast DDS will read, without a dependency of its own.

#include <map>
#include <string>
#include <string_view>
#include <vector>

namespace duo::security::detail {

struct XmlElement {
  std::string name;
  std::map<std::string, std::string> attributes;
  std::string text;  // its own character data, concatenated (not its children's)
  std::vector<XmlElement> children;

  //! Its child elements named `name`, in document order.
  std::vector<const XmlElement*> all(std::string_view child) const;
  //! The first child element named `name`, or nullptr.
  const XmlElement* first(std::string_view child) const;
};

//! The root element; throws std::invalid_argument "line N: <what>" on malformed XML.
XmlElement parse_xml(std::string_view text);

//! `text` with &, <, > and quotes escaped, for writing.
std::string xml_escape(std::string_view text);

}  // namespace duo::security::detail
