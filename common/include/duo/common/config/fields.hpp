#pragma once
// One declarative list of a config struct's fields drives everything done with it, as
// Drake's Serialize(Archive*) does. A struct lists its fields once:
//
//   struct LoopConfig {
//     double rate{100};
//     std::string port{"/dev/ttyUSB0"};
//     template <typename Archive>
//     void describe(Archive& a) {
//       a.field("rate", rate, "Hz", Rule::in(10, 2000), "control loop rate");
//       a.field("port", port, "", Rule::non_empty(), "serial port of the servos");
//       a.check(rate < 1000 || port.empty(), "rate", "must be below 1000 Hz on a serial port");
//     }
//   };
//
// and these archives walk it: KeyLister (the allowed keys), Reader (YAML onto the struct,
// refusing unknown keys with a near-miss suggestion, wrong types and values out of range, each
// with its key path), Validator (the same rules on a struct built in code) and Printer (the
// effective values as commented YAML, for --print-config). A nested struct is a `section`.
// The default of a field is its member initialiser: nothing else states it.

#include <filesystem>
#include <map>
#include <ostream>
#include <sstream>
#include <string>
#include <vector>

#include "duo/common/config/codec.hpp"
#include "duo/common/config/node.hpp"
#include "duo/common/config/rule.hpp"

namespace duo::config {

class KeyLister;

//! A struct with a field list.
template <typename T>
concept Describable = requires(T& t, KeyLister& a) {
  t.describe(a);
};

//! The names of a struct's fields, in order.
class KeyLister {
 public:
  template <typename T>
  void field(const char* name, T&, const char* = "", const Rule& = {}, const char* = "") {
    names.emplace_back(name);
  }
  template <typename T>
  void section(const char* name, T&, const char* = "") {
    names.emplace_back(name);
  }
  void check(bool, const char*, const std::string&) {}
  std::vector<std::string> names;
};

template <Describable T>
void read_into(const Field& field, T& value);

//! Reads a YAML mapping onto a struct: a key that is given overrides its member; a key that is
//! not keeps the member's value.
class Reader {
 public:
  explicit Reader(Mapping mapping) : mapping_(std::move(mapping)) {}

  template <typename T>
  void field(const char* name, T& member, const char* unit = "", const Rule& rule = {},
             const char* = "") {
    const auto f = mapping_.optional(name);
    if (!f) return;
    T value = Codec<T>::decode(*f);
    const std::string why = Codec<T>::check(value, rule, unit);
    if (!why.empty()) f->fail(why);
    member = std::move(value);
  }
  template <typename T>
  void section(const char* name, T& member, const char* = "") {
    read_into(mapping_.self().child(name), member);
  }
  //! A rule across fields, stated after them: refused at `key` with `what` when not `ok`.
  void check(bool ok, const char* key, const std::string& what) {
    if (!ok) mapping_.self().child(key).fail(what);
  }

 private:
  Mapping mapping_;
};

//! Runs a struct's rules on its current values (a struct built in code, or a request decoded
//! from the wire); a refusal names `where` and the key path under `path`.
class Validator {
 public:
  Validator(std::string where, std::string path)
      : where_(std::move(where)), path_(std::move(path)) {}

  template <typename T>
  void field(const char* name, T& member, const char* unit = "", const Rule& rule = {},
             const char* = "") {
    const std::string why = Codec<T>::check(member, rule, unit);
    if (!why.empty()) throw ConfigError(where_, join_path(path_, name), why);
  }
  template <typename T>
  void section(const char* name, T& member, const char* = "") {
    Validator inner(where_, join_path(path_, name));
    member.describe(inner);
  }
  void check(bool ok, const char* key, const std::string& what) {
    if (!ok) throw ConfigError(where_, join_path(path_, key), what);
  }

 private:
  std::string where_;
  std::string path_;
};

//! Each field's value as YAML text, by key path (the defaults, for Printer to compare with).
class ValueRecorder {
 public:
  explicit ValueRecorder(std::string path = "") : path_(std::move(path)) {}
  template <typename T>
  void field(const char* name, T& member, const char* = "", const Rule& = {}, const char* = "") {
    values[join_path(path_, name)] = Codec<T>::encode(member);
  }
  template <typename T>
  void section(const char* name, T& member, const char* = "") {
    ValueRecorder inner(join_path(path_, name));
    member.describe(inner);
    values.merge(inner.values);
  }
  void check(bool, const char*, const std::string&) {}
  std::map<std::string, std::string> values;

 private:
  std::string path_;
};

//! Writes the effective values as YAML that the Reader reads back, each line commented with
//! its help, unit, rule and, where it differs, the default.
class Printer {
 public:
  Printer(std::ostream& out, const std::map<std::string, std::string>& defaults, std::string path,
          int indent)
      : out_(out), defaults_(defaults), path_(std::move(path)), indent_(indent) {}

  template <typename T>
  void field(const char* name, T& member, const char* unit = "", const Rule& rule = {},
             const char* help = "") {
    const std::string key = join_path(path_, name);
    const std::string value = Codec<T>::encode(member);
    const auto d = defaults_.find(key);
    line(name, value,
         comment(help, unit, rule.summary(),
                 d != defaults_.end() && d->second != value ? d->second : ""));
  }
  template <typename T>
  void section(const char* name, T& member, const char* help = "") {
    out_ << std::string(indent_, ' ') << name << ":";
    if (*help != '\0') out_ << "  # " << help;
    out_ << "\n";
    Printer inner(out_, defaults_, join_path(path_, name), indent_ + 2);
    member.describe(inner);
  }
  void check(bool, const char*, const std::string&) {}

 private:
  static std::string comment(const std::string& help, const std::string& unit,
                             const std::string& rule, const std::string& differing_default);
  void line(const char* name, const std::string& value, const std::string& comment);

  std::ostream& out_;
  const std::map<std::string, std::string>& defaults_;
  std::string path_;
  int indent_;
};

// --- the operations ----------------------------------------------------------------------------

//! Reads `field` (a mapping, or absent: all defaults kept) onto `value`. Throws ConfigError.
template <Describable T>
void read_into(const Field& field, T& value) {
  KeyLister keys;
  value.describe(keys);
  Reader reader(Mapping(field, keys.names, /*absent_is_empty=*/true));
  value.describe(reader);
}

//! Reads `section` of a document's root ("" for the whole document) over `value`; unknown keys
//! at the top are refused too.
template <Describable T>
void read_section(const Field& root, const std::string& section, T& value) {
  if (section.empty()) return read_into(root, value);
  Mapping top(root, {section}, /*absent_is_empty=*/true);
  read_into(root.child(section), value);
}

//! Reads `section` of a YAML file over `defaults`. An empty path gives the defaults.
//! Throws ConfigError.
template <Describable T>
T read_file(const std::filesystem::path& file, const std::string& section = "", T value = {}) {
  read_section(load_file(file), section, value);
  return value;
}

//! The same from YAML text, `display_name` naming it in errors.
template <Describable T>
T read_text(const std::string& yaml, const std::string& display_name,
            const std::string& section = "", T value = {}) {
  read_section(load_text(yaml, display_name), section, value);
  return value;
}

//! Throws ConfigError("<where>: <path.key>: ...") for the first field breaking its rule.
template <Describable T>
void validate(const T& value, const std::string& where, const std::string& path = "") {
  T copy = value;  // describe() is one non-const list for every archive; validating reads only
  Validator v(where, path);
  copy.describe(v);
}

//! The effective values as commented YAML, under `section` when given ("bridge:").
template <Describable T>
std::string to_yaml(const T& value, const std::string& section = "") {
  T defaults{};
  ValueRecorder recorder(section);
  defaults.describe(recorder);
  std::ostringstream out;
  T copy = value;
  if (section.empty()) {
    Printer p(out, recorder.values, "", 0);
    copy.describe(p);
  } else {
    out << section << ":\n";
    Printer p(out, recorder.values, section, 2);
    copy.describe(p);
  }
  return out.str();
}

}  // namespace duo::config
