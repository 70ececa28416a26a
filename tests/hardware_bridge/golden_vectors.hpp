#pragma once
// The shared golden vectors (../shared/dynamixel/golden-vectors.txt), loaded for tests.

#include <fstream>
#include <map>
#include <stdexcept>
#include <string>

#include "duo/hardware_bridge/protocol.hpp"

namespace duo::hardware_bridge::test {

inline std::map<std::string, Bytes> load_golden_vectors() {
  const std::string path = std::string(DUO_SHARED_DIR) + "/dynamixel/golden-vectors.txt";
  std::ifstream in(path);
  if (!in) throw std::runtime_error("cannot read " + path);
  std::map<std::string, Bytes> vectors;
  std::string line;
  while (std::getline(in, line)) {
    if (line.empty() || line[0] == '#') continue;
    const auto bar = line.find('|');
    if (bar == std::string::npos) continue;
    std::string name = line.substr(0, bar);
    name.erase(name.find_last_not_of(" \t") + 1);
    vectors[name] = from_hex(line.substr(bar + 1));
  }
  return vectors;
}

inline const Bytes& golden(const std::string& name) {
  static const auto vectors = load_golden_vectors();
  return vectors.at(name);
}

}  // namespace duo::hardware_bridge::test
