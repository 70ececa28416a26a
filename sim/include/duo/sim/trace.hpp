#pragma once
// The trace file: JSON lines, one header line, then one line per sample of every body
// (docs/simulator.md gives the format), and a reset line where the world was put back at
// the start (Simulation::reset). The demo's report and plots read it.

#include <filesystem>
#include <fstream>
#include <string>

#include "duo/sim/world.hpp"

namespace duo::sim {

class TraceWriter {
 public:
  //! Opens (truncates) `path` and writes the header line: scenario name, step, the net's
  //! links, the objects' sizes and the static boxes. Throws std::runtime_error naming the file
  //! when it cannot be written.
  TraceWriter(const std::filesystem::path& path, const std::string& scenario, const World& world,
              const std::vector<ObjectSetup>& objects);
  //! One sample line: time, both robots, every object, the net's points, the contact counts.
  void write(const World& world);
  //! A reset line ({"type":"reset",...}: a line with a "type" is no sample, as the header):
  //! the world was put back at the start at its time t, by `who`, the `count`th reset.
  void write_reset(const World& world, const std::string& who, std::uint64_t count);
  void flush() { out_.flush(); }
  std::uint64_t samples() const { return samples_; }

 private:
  std::filesystem::path path_;
  std::ofstream out_;
  std::uint64_t samples_{0};
};

}  // namespace duo::sim
