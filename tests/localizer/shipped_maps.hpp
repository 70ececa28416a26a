#pragma once
// Every shipped scenario's map with its distance field, loaded once per test program.

#include <memory>
#include <string>
#include <vector>

#include "duo/core/distance_field.hpp"
#include "duo/core/scenario.hpp"
#include "synthetic_scan.hpp"

namespace duo::test {

struct ShippedMap {
  std::string name;
  core::Scenario scenario;
  core::DistanceField field;
};

inline const std::vector<std::unique_ptr<ShippedMap>>& shipped_maps() {
  static const auto maps = [] {
    std::vector<std::unique_ptr<ShippedMap>> out;
    for (const auto& path : shipped_scenarios()) {
      core::Scenario s = core::load_scenario(path);
      core::DistanceField field(s.grid);
      out.push_back(std::make_unique<ShippedMap>(
          ShippedMap{path.stem().string(), std::move(s), std::move(field)}));
    }
    return out;
  }();
  return maps;
}

}  // namespace duo::test
