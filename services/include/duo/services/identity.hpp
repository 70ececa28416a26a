#pragma once
// DDS identities as the middleware's API carries them, in our own types so that no caller sees
// Fast DDS: an endpoint's GUID, and a sample's identity (its writer and sequence number).

#include <array>
#include <compare>
#include <cstdint>

namespace duo::services {

//! A DDS endpoint's GUID: 12 bytes of participant prefix, then 4 of entity id. All zeros is
//! DDS's "unknown" GUID.
struct Guid {
  std::array<std::uint8_t, 16> bytes{};
  auto operator<=>(const Guid&) const = default;
};

//! One sample: the GUID of the writer that sent it and its sequence number (DDS's 64-bit
//! sequence number, high word first).
struct SampleId {
  //! DDS's "unknown" sequence number (high -1, low 0), as DDS's own default identity has.
  static constexpr std::uint64_t kUnknownSequence = 0xFFFF'FFFF'0000'0000ULL;
  Guid writer;
  std::uint64_t sequence{kUnknownSequence};
  bool operator==(const SampleId&) const = default;
};

}  // namespace duo::services
