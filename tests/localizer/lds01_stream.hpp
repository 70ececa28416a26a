#pragma once
// LDS-01 byte streams for the tests, made from the notes' packet layout by the project's own
// encoder (whose bytes the layout test checks one by one).

#include <array>
#include <cstdint>
#include <random>
#include <vector>

#include "duo/localizer/lds01_protocol.hpp"
#include "duo/localizer/revolution.hpp"

namespace duo::localizer::test {

//! A revolution whose every reading is distinct and decodable: reading i at (0.5 + i / 200) m
//! (0.5 .. 2.295 m), intensity 100 + i; `seed` shifts the ranges so two revolutions differ.
inline std::array<Reading, kReadingsPerRevolution> distinct_readings(int seed = 0) {
  std::array<Reading, kReadingsPerRevolution> r{};
  for (int i = 0; i < kReadingsPerRevolution; ++i) {
    r[static_cast<std::size_t>(i)] =
        Reading{0.5 + i / 200.0 + seed * 0.001, static_cast<std::uint16_t>(100 + i + seed)};
  }
  return r;
}

inline lds01::PacketBytes packet_of(const std::array<Reading, kReadingsPerRevolution>& readings,
                                    int k, std::uint16_t speed = 3000) {
  std::array<Reading, lds01::kReadingsPerPacket> six{};
  for (int j = 0; j < lds01::kReadingsPerPacket; ++j) {
    six[static_cast<std::size_t>(j)] = readings[static_cast<std::size_t>(6 * k + j)];
  }
  return lds01::encode_packet(k, speed, six);
}

inline void append(std::vector<std::uint8_t>& to, const lds01::PacketBytes& packet) {
  to.insert(to.end(), packet.begin(), packet.end());
}

//! The 2520 bytes of a revolution.
inline std::vector<std::uint8_t> revolution_bytes(
    const std::array<Reading, kReadingsPerRevolution>& readings, std::uint16_t speed = 3000) {
  std::vector<std::uint8_t> bytes;
  for (int k = 0; k < lds01::kPacketsPerRevolution; ++k)
    append(bytes, packet_of(readings, k, speed));
  return bytes;
}

}  // namespace duo::localizer::test
