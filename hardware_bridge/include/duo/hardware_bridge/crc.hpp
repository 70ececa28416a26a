#pragma once
// CRC-16 of Dynamixel Protocol 2.0 (CRC-16/BUYPASS: polynomial 0x8005, no reflection, init 0).

#include <cstdint>
#include <span>

namespace duo::hardware_bridge {

//! CRC over `bytes`, continuing from `crc` (0 for a fresh packet). Continuing matters for the
//! Fast Sync Read reply, whose per-servo CRCs run over everything before them.
std::uint16_t crc16(std::span<const std::uint8_t> bytes, std::uint16_t crc = 0);

}  // namespace duo::hardware_bridge
