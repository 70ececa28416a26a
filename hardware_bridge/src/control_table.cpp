#include "duo/hardware_bridge/control_table.hpp"

#include <algorithm>
#include <array>

namespace duo::hardware_bridge::xm430 {
namespace {

constexpr Access R = Access::kRead;
constexpr Access RW = Access::kReadWrite;

// XM430-W210-T, e-manual control table. Read-only fields carry their typical idle values;
// limits of read-only fields are unused.
constexpr std::array kFields = {
    // EEPROM area
    Field{"Model Number", 0, 2, R, true, 1030, 0, 0},
    Field{"Model Information", 2, 4, R, true, 0, 0, 0},
    Field{"Firmware Version", 6, 1, R, true, 48, 0, 0},
    Field{"ID", 7, 1, RW, true, 1, 0, 252},
    Field{"Baud Rate", 8, 1, RW, true, 1, 0, 7},
    Field{"Return Delay Time", 9, 1, RW, true, 250, 0, 254},
    Field{"Drive Mode", 10, 1, RW, true, 0, 0, 13},
    Field{"Operating Mode", 11, 1, RW, true, 3, 0, 16},
    Field{"Secondary ID", 12, 1, RW, true, 255, 0, 255},
    Field{"Protocol Type", 13, 1, RW, true, 2, 1, 2},
    Field{"Homing Offset", 20, 4, RW, true, 0, -1044479, 1044479},
    Field{"Moving Threshold", 24, 4, RW, true, 10, 0, 1023},
    Field{"Temperature Limit", 31, 1, RW, true, 80, 0, 100},
    Field{"Max Voltage Limit", 32, 2, RW, true, 160, 95, 160},
    Field{"Min Voltage Limit", 34, 2, RW, true, 95, 95, 160},
    Field{"PWM Limit", 36, 2, RW, true, 885, 0, 885},
    Field{"Current Limit", 38, 2, RW, true, 1193, 0, 1193},
    Field{"Velocity Limit", 44, 4, RW, true, 200, 0, 1023},
    Field{"Max Position Limit", 48, 4, RW, true, 4095, 0, 4095},
    Field{"Min Position Limit", 52, 4, RW, true, 0, 0, 4095},
    Field{"Startup Configuration", 60, 1, RW, true, 0, 0, 3},
    Field{"Shutdown", 63, 1, RW, true, 52, 0, 255},
    // RAM area
    Field{"Torque Enable", 64, 1, RW, false, 0, 0, 1},
    Field{"LED", 65, 1, RW, false, 0, 0, 1},
    Field{"Status Return Level", 68, 1, RW, false, 2, 0, 2},
    Field{"Registered Instruction", 69, 1, R, false, 0, 0, 0},
    Field{"Hardware Error Status", 70, 1, R, false, 0, 0, 0},
    Field{"Velocity I Gain", 76, 2, RW, false, 1920, 0, 16383},
    Field{"Velocity P Gain", 78, 2, RW, false, 100, 0, 16383},
    Field{"Position D Gain", 80, 2, RW, false, 0, 0, 16383},
    Field{"Position I Gain", 82, 2, RW, false, 0, 0, 16383},
    Field{"Position P Gain", 84, 2, RW, false, 800, 0, 16383},
    Field{"Feedforward 2nd Gain", 88, 2, RW, false, 0, 0, 16383},
    Field{"Feedforward 1st Gain", 90, 2, RW, false, 0, 0, 16383},
    Field{"Bus Watchdog", 98, 1, RW, false, 0, 0, 127},
    Field{"Goal PWM", 100, 2, RW, false, 0, -885, 885},
    Field{"Goal Current", 102, 2, RW, false, 0, -1193, 1193},
    Field{"Goal Velocity", 104, 4, RW, false, 0, -1023, 1023},
    Field{"Profile Acceleration", 108, 4, RW, false, 0, 0, 32767},
    Field{"Profile Velocity", 112, 4, RW, false, 0, 0, 32767},
    Field{"Goal Position", 116, 4, RW, false, 0, -1048575, 1048575},
    Field{"Realtime Tick", 120, 2, R, false, 0, 0, 0},
    Field{"Moving", 122, 1, R, false, 0, 0, 0},
    Field{"Moving Status", 123, 1, R, false, 0, 0, 0},
    Field{"Present PWM", 124, 2, R, false, 0, 0, 0},
    Field{"Present Current", 126, 2, R, false, 0, 0, 0},
    Field{"Present Velocity", 128, 4, R, false, 0, 0, 0},
    Field{"Present Position", 132, 4, R, false, 0, 0, 0},
    Field{"Velocity Trajectory", 136, 4, R, false, 0, 0, 0},
    Field{"Position Trajectory", 140, 4, R, false, 0, 0, 0},
    Field{"Present Input Voltage", 144, 2, R, false, 120, 0, 0},
    Field{"Present Temperature", 146, 1, R, false, 30, 0, 0},
    Field{"Backup Ready", 147, 1, R, false, 0, 0, 0},
};

static_assert(std::is_sorted(kFields.begin(), kFields.end(),
                             [](const Field& a, const Field& b) { return a.address < b.address; }));

}  // namespace

std::span<const Field> fields() { return kFields; }

const Field* field_at(std::uint16_t address) {
  for (const auto& f : kFields) {
    if (f.address == address) return &f;
  }
  return nullptr;
}

namespace {
constexpr std::array<int, 8> kBauds = {9600,    57600,   115200,  1000000,
                                       2000000, 3000000, 4000000, 4500000};
}

std::optional<std::uint8_t> baud_rate_code(int baud) {
  for (std::size_t i = 0; i < kBauds.size(); ++i) {
    if (kBauds[i] == baud) return static_cast<std::uint8_t>(i);
  }
  return std::nullopt;
}

std::optional<int> baud_from_code(std::uint8_t code) {
  if (code >= kBauds.size()) return std::nullopt;
  return kBauds[code];
}

std::string describe_hardware_error(std::uint8_t bits) {
  static constexpr std::pair<std::uint8_t, const char*> kNames[] = {
      {kInputVoltageError, "input voltage"}, {kOverheatingError, "overheating"},
      {kMotorEncoderError, "motor encoder"}, {kElectricalShockError, "electrical shock"},
      {kOverloadError, "overload"},
  };
  std::string out;
  for (const auto& [bit, name] : kNames) {
    if (bits & bit) {
      if (!out.empty()) out += ", ";
      out += name;
    }
  }
  if (bits & ~0x3D) {
    if (!out.empty()) out += ", ";
    out += "unknown bits";
  }
  return out.empty() ? "none" : out;
}

}  // namespace duo::hardware_bridge::xm430
