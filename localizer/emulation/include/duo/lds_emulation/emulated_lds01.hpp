#pragma once
// An emulated LDS-01 on a pseudo-terminal: the program under test opens the pty's slave (or a
// stable symlink to it) as it would open /dev/ttyUSB0. Its owner pushes the readings in the
// order the scanner takes them (reading 0..359 of each revolution, repeating); packet k goes
// out, byte-exact to the notes (lds01::encode_packet), as soon as its six readings are in, but
// only while the scanner streams: from a 'b' received to an 'e'. Like the emulated servo bus
// it can be unplugged (the pty closed: the reader sees a hang-up; the motor stops, as the
// scanner loses its USB power) and plugged back in (a new pty behind the same symlink).
//
// It keeps no clock of its own: the owner pushes each reading at its instant (the simulator's
// scanner on simulated time, a test at its own pace).

#include <array>
#include <atomic>
#include <cstdint>
#include <filesystem>
#include <mutex>
#include <string>
#include <thread>

#include "duo/localizer/lds01_protocol.hpp"
#include "duo/localizer/revolution.hpp"

namespace duo::localizer {

struct EmulatedLds01Options {
  //! When set, a symlink to the pty's slave, re-pointed on plug(); e.g. <pty-dir>/left-lidar.
  std::filesystem::path link;
  double rpm{300.0};  // what the speed field says (rpm * 10), in (0, 6553.5]
  //! Streaming from the start, as if a 'b' had come (the real scanner waits for one).
  bool streaming{false};
};

struct EmulatedLds01Stats {
  std::uint64_t readings{0};         // pushed
  std::uint64_t packets_sent{0};     // written whole
  std::uint64_t packets_silent{0};   // complete while not streaming: not sent, as the scanner
  std::uint64_t packets_dropped{0};  // the reader not draining the pty: lost (whole or cut)
  std::uint64_t bytes_out{0};
  std::uint64_t starts{0};       // 'b' received
  std::uint64_t stops{0};        // 'e' received
  std::uint64_t other_bytes{0};  // anything else received (the scanner ignores it)
};

class EmulatedLds01 {
 public:
  //! Opens the pty and starts listening for commands. Throws std::runtime_error (openpty, the
  //! symlink), std::invalid_argument (an rpm the speed field cannot carry).
  explicit EmulatedLds01(EmulatedLds01Options options = {});
  ~EmulatedLds01();
  EmulatedLds01(const EmulatedLds01&) = delete;
  EmulatedLds01& operator=(const EmulatedLds01&) = delete;

  //! What to open: the symlink when one was asked for, else the slave device.
  std::string port() const;
  //! The current slave device (/dev/pts/N).
  std::string slave_path() const;

  //! The next reading of the revolution (index next_index()); writes its packet when it is the
  //! packet's sixth and the scanner streams. Thread-safe, never blocks: a pty nobody drains
  //! drops the packet (counted).
  void push(const Reading& reading);
  //! The index (0..359) the next push fills.
  int next_index() const;
  void set_rpm(double rpm);
  //! Between a 'b' and an 'e' (or since the start with options.streaming).
  bool streaming() const { return streaming_.load(); }

  //! Closes the pty (the cable is pulled), removes the symlink and stops the motor: opening the
  //! port fails until plug(). The revolution being pushed goes on counting (the owner's clock).
  void unplug();
  //! A new pty, the symlink re-pointed; the motor off until a 'b'.
  void plug();
  bool plugged() const;

  EmulatedLds01Stats stats() const;

 private:
  void open_pty();
  void close_pty();
  void serve();
  void write_packet(const lds01::PacketBytes& packet);

  EmulatedLds01Options options_;
  mutable std::mutex pty_mutex_;  // the fds and the slave's name
  int master_{-1};
  int slave_keepalive_{-1};  // keeps the pty up between opens by the program under test
  std::string slave_path_;

  mutable std::mutex push_mutex_;  // the packet being filled, rpm, stats_
  std::array<Reading, lds01::kReadingsPerPacket> pending_{};
  int next_{0};
  std::uint16_t speed_{3000};
  EmulatedLds01Stats stats_;

  std::atomic<bool> streaming_{false};
  std::atomic<bool> stop_{false};
  std::thread thread_;
};

}  // namespace duo::localizer
