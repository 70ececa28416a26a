#pragma once
// A systemd unit file read the simple way the tests need: [Section] headers, Key=Value lines
// (a key may repeat; a value may go on over lines ending in a backslash), comments (# and ;)
// and blank lines skipped. No specifier or quote handling: the tests compare the text.

#include <filesystem>
#include <ostream>
#include <string>
#include <utility>
#include <vector>

namespace duo::test {

class UnitFile {
 public:
  //! Reads `path`; throws std::runtime_error naming the file and line of a line it cannot read.
  explicit UnitFile(const std::filesystem::path& path);

  //! The file's name, e.g. "duo-bridge@.service".
  const std::string& name() const { return name_; }
  //! "service", "target", ...
  std::string type() const;
  bool is_template() const;
  //! The name systemd would load for robot `instance`: "duo-bridge@left.service" for a
  //! template, the name itself otherwise.
  std::string instance_name(const std::string& instance) const;

  //! Every value of `key` in `section`, in file order (empty when absent).
  std::vector<std::string> values(const std::string& section, const std::string& key) const;
  //! Every value of `key`, each split at whitespace: "After=a b" and "After=c" give a, b, c.
  std::vector<std::string> words(const std::string& section, const std::string& key) const;
  //! The last value of `key` (the one systemd applies to a single-valued setting), or "".
  std::string last(const std::string& section, const std::string& key) const;
  bool has(const std::string& section, const std::string& key) const;

 private:
  struct Entry {
    std::string section, key, value;
  };
  std::string name_;
  std::vector<Entry> entries_;
};

//! GoogleTest shows a unit parameter by its name.
inline void PrintTo(const UnitFile& unit, std::ostream* os) { *os << unit.name(); }

}  // namespace duo::test
