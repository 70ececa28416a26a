// Build-time generator: the ROS 2 message definition (.msg text, encoding "ros2msg") of every
// struct in our IDL, written as a C++ table (see duo/mission/ros2msg.hpp).
//   duo-idl-to-ros2msg IDL_ROOT OUT.cpp FILE.idl...
// Reads the subset of IDL our files use (modules, structs, members of primitive, string,
// nested, sequence<T>, sequence<T, N> and array types; #-lines and comments are skipped) and
// fails, naming the file and the token, on anything else, so a new IDL construct cannot be
// silently mistranslated.
#include <cctype>
#include <fstream>
#include <iostream>
#include <map>
#include <set>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

namespace {

struct Struct {
  std::vector<std::string> scope;  // {"duo_msgs", "msg"}
  std::string name;                // "ControllerStatus"
  std::string fields;              // its .msg lines
  std::vector<std::string> deps;   // scoped names of the nested types, in field order
  std::string scoped() const { return scope[0] + "::" + scope[1] + "::" + name; }
};

std::string strip_comments(const std::string& text) {
  std::string out;
  std::istringstream in(text);
  std::string line;
  bool in_block = false;
  while (std::getline(in, line)) {
    std::string kept;
    for (std::size_t i = 0; i < line.size(); ++i) {
      if (in_block) {
        if (line.compare(i, 2, "*/") == 0) {
          in_block = false;
          ++i;
        }
      } else if (line.compare(i, 2, "/*") == 0) {
        in_block = true;
        ++i;
      } else if (line.compare(i, 2, "//") == 0) {
        break;
      } else {
        kept += line[i];
      }
    }
    const auto first = kept.find_first_not_of(" \t\r");
    if (first != std::string::npos && kept[first] == '#') continue;  // preprocessor
    out += kept + "\n";
  }
  return out;
}

std::vector<std::string> tokenize(const std::string& text) {
  std::vector<std::string> tokens;
  for (std::size_t i = 0; i < text.size();) {
    const char c = text[i];
    if (std::isspace(static_cast<unsigned char>(c)) != 0) {
      ++i;
    } else if (std::isalnum(static_cast<unsigned char>(c)) != 0 || c == '_' || c == ':') {
      std::size_t j = i;
      while (j < text.size() && (std::isalnum(static_cast<unsigned char>(text[j])) != 0 ||
                                 text[j] == '_' || text[j] == ':')) {
        ++j;
      }
      tokens.push_back(text.substr(i, j - i));
      i = j;
    } else {
      tokens.emplace_back(1, c);
      ++i;
    }
  }
  return tokens;
}

const std::map<std::string, std::string>& primitives() {
  static const std::map<std::string, std::string> m = {
      {"boolean", "bool"},    {"octet", "byte"},    {"char", "char"},      {"int8", "int8"},
      {"uint8", "uint8"},     {"int16", "int16"},   {"uint16", "uint16"},  {"int32", "int32"},
      {"uint32", "uint32"},   {"int64", "int64"},   {"uint64", "uint64"},  {"short", "int16"},
      {"long", "int32"},      {"float", "float32"}, {"double", "float64"}, {"string", "string"},
      {"wstring", "wstring"},
  };
  return m;
}

class Parser {
 public:
  Parser(std::string file, std::vector<std::string> tokens)
      : file_(std::move(file)), tokens_(std::move(tokens)) {}

  void parse(std::vector<Struct>& out) {
    while (pos_ < tokens_.size()) {
      const std::string t = next();
      if (t == "module") {
        scope_.push_back(next());
        expect("{");
      } else if (t == "}" && !scope_.empty()) {
        scope_.pop_back();
        expect(";");
      } else if (t == "struct") {
        out.push_back(parse_struct());
      } else {
        fail("unexpected '" + t + "'");
      }
    }
  }

 private:
  Struct parse_struct() {
    if (scope_.size() != 2) fail("a struct outside module pkg { module msg|srv {");
    Struct s{scope_, next(), "", {}};
    expect("{");
    while (peek() != "}") {
      std::string type;
      std::string suffix;
      std::string dep;
      if (peek() == "sequence") {
        next();
        expect("<");
        type = element_type(dep);
        if (peek() == ",") {
          next();
          suffix = "[<=" + number() + "]";
        } else {
          suffix = "[]";
        }
        expect(">");
      } else {
        type = element_type(dep);
      }
      const std::string name = next();
      if (peek() == "[") {
        if (!suffix.empty()) fail("an array of sequences");
        next();
        suffix = "[" + number() + "]";
        expect("]");
      }
      expect(";");
      s.fields += type + suffix + " " + name + "\n";
      if (!dep.empty()) s.deps.push_back(dep);
    }
    expect("}");
    expect(";");
    return s;
  }

  //! A member's element type in .msg spelling; `dep` gets the scoped name of a nested type.
  std::string element_type(std::string& dep) {
    std::string t = next();
    if (t == "unsigned") {
      t = next();
      if (t == "long" && peek() == "long") return next(), "uint64";
      if (t == "long") return "uint32";
      if (t == "short") return "uint16";
      fail("unsigned " + t);
    }
    if (t == "long" && peek() == "long") return next(), "int64";
    if (t == "string" && peek() == "<") fail("a bounded string (the messages refuse them)");
    const auto p = primitives().find(t);
    if (p != primitives().end()) return p->second;
    // A nested type, pkg::msg::Type: "Type" in its own package, else "pkg/Type" (as ROS 2's
    // .msg files write them).
    const auto first = t.find("::");
    const auto last = t.rfind("::");
    if (first == std::string::npos || first == last) fail("unknown type '" + t + "'");
    dep = t;
    const std::string pkg = t.substr(0, first);
    const std::string name = t.substr(last + 2);
    return pkg == scope_[0] ? name : pkg + "/" + name;
  }

  std::string number() {
    const std::string n = next();
    if (n.empty() || n.find_first_not_of("0123456789") != std::string::npos) {
      fail("expected a number, got '" + n + "'");
    }
    return n;
  }
  const std::string& peek() {
    if (pos_ >= tokens_.size()) fail("unexpected end of file");
    return tokens_[pos_];
  }
  std::string next() {
    std::string t = peek();
    ++pos_;
    return t;
  }
  void expect(const std::string& t) {
    const std::string got = next();
    if (got != t) fail("expected '" + t + "', got '" + got + "'");
  }
  [[noreturn]] void fail(const std::string& what) {
    throw std::runtime_error(file_ + ": " + what + " (token " + std::to_string(pos_) + ")");
  }

  std::string file_;
  std::vector<std::string> tokens_;
  std::size_t pos_{0};
  std::vector<std::string> scope_;
};

//! The nested types `s` needs, each once, depth first in field order (rosbag2's order).
void collect(const std::map<std::string, const Struct*>& by_name, const Struct& s,
             std::vector<const Struct*>& order, std::set<std::string>& seen) {
  for (const auto& d : s.deps) {
    if (!seen.insert(d).second) continue;
    const auto it = by_name.find(d);
    if (it == by_name.end()) throw std::runtime_error(s.scoped() + ": no IDL defines " + d);
    order.push_back(it->second);
    collect(by_name, *it->second, order, seen);
  }
}

std::string literal(const std::string& text) { return "R\"ros2msg(" + text + ")ros2msg\""; }

}  // namespace

int main(int argc, char** argv) {
  if (argc < 4) {
    std::cerr << "usage: duo-idl-to-ros2msg IDL_ROOT OUT.cpp FILE.idl...\n";
    return 2;
  }
  try {
    std::vector<Struct> structs;
    for (int i = 3; i < argc; ++i) {
      std::ifstream in(argv[i]);
      if (!in) throw std::runtime_error(std::string(argv[i]) + ": cannot read");
      std::stringstream text;
      text << in.rdbuf();
      Parser(argv[i], tokenize(strip_comments(text.str()))).parse(structs);
    }
    std::map<std::string, const Struct*> by_name;
    for (const auto& s : structs) {
      if (!by_name.emplace(s.scoped(), &s).second) {
        throw std::runtime_error(s.scoped() + " is defined twice");
      }
    }
    std::ostringstream out;
    out << "// Generated by duo-idl-to-ros2msg from idl/ (mission/tools/idl_to_ros2msg.cpp).\n"
        << "#include \"ros2msg_table.hpp\"\n\nnamespace duo::mission::detail {\n\n"
        << "const std::vector<MessageDefinition>& definitions() {\n"
        << "  static const std::vector<MessageDefinition> table = {\n";
    for (const auto& s : structs) {
      // rosbag2's full text: the type's own definition, then for each dependency a blank
      // line, a line of 80 '=', "MSG: pkg/Type" and its definition.
      std::vector<const Struct*> deps;
      std::set<std::string> seen;
      collect(by_name, s, deps, seen);
      std::string full = s.fields;
      for (const Struct* d : deps) {
        full += "\n" + std::string(80, '=') + "\nMSG: " + d->scope[0] + "/" + d->name + "\n" +
                d->fields;
      }
      const std::string ros = s.scope[0] + "/" + s.scope[1] + "/" + s.name;
      const std::string dds = s.scope[0] + "::" + s.scope[1] + "::dds_::" + s.name + "_";
      out << "      {\"" << dds << "\", \"" << ros << "\",\n       " << literal(s.fields)
          << ",\n       " << literal(full) << "},\n";
    }
    out << "  };\n  return table;\n}\n\n}  // namespace duo::mission::detail\n";
    const std::string path = argv[2];
    std::ofstream file(path);
    file << out.str();
    if (!file.flush()) throw std::runtime_error(path + ": cannot write");
  } catch (const std::exception& e) {
    std::cerr << "duo-idl-to-ros2msg: " << e.what() << "\n";
    return 1;
  }
  return 0;
}
