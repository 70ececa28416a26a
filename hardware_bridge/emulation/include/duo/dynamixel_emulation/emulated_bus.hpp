#pragma once
// Emulated XM430 servos on one pseudo-terminal: the program under test opens the pty's slave
// (or a stable symlink to it) as it would open /dev/ttyUSB0 and cannot tell the difference.
// The bus answers every instruction of Protocol 2.0 the servos know, in the order real servos
// would, after their Return Delay Time; it records what it was sent, and it can be unplugged
// (the pty closed: the reader sees a hang-up) and plugged back in (a new pty behind the same
// symlink, as udev re-creates /dev/serial/by-id/...).
//
// Bytes sent at a baud rate other than the servos' (read from the pty's termios) are garbage
// to them: they answer nothing, as on a real bus.

#include <atomic>
#include <chrono>
#include <cstdint>
#include <deque>
#include <filesystem>
#include <functional>
#include <map>
#include <memory>
#include <mutex>
#include <string>
#include <thread>
#include <vector>

#include "duo/dynamixel_emulation/emulated_servo.hpp"
#include "duo/dynamixel_emulation/emulator_clock.hpp"
#include "duo/hardware_bridge/packet_parser.hpp"

namespace duo::hardware_bridge {

struct EmulatedBusOptions {
  //! The servos on the bus (a robot: IDs 1 and 2, the right one reversed by the bridge).
  std::vector<EmulatedServoOptions> servos{EmulatedServoOptions{.id = 1},
                                           EmulatedServoOptions{.id = 2}};
  //! When set, a symlink to the pty's slave, re-pointed on plug(); e.g. <pty-dir>/left.
  std::filesystem::path link;
  //! The clock of the servos (Bus Watchdog, return delay); the steady clock when null.
  std::shared_ptr<EmulatorClock> clock;
  //! How many received packets received() keeps (the oldest are dropped; 0 keeps none).
  std::size_t record_limit{100000};
  //! SCHED_FIFO priority of the thread that answers (0: normal scheduling). A benchmark sets
  //! it so the emulator answers as promptly as real servos do on a loaded machine.
  int realtime_priority{0};
  //! Run first on the answering thread, before it serves: the simulator sets its own thread
  //! priorities there (one warning for all its buses when refused).
  std::function<void()> on_serve_start;
};

//! One instruction packet the bus received, stamped on the emulator clock.
struct ReceivedPacket {
  std::chrono::nanoseconds time;
  Packet packet;
};

struct EmulatedBusStats {
  std::uint64_t bytes_in{0};
  std::uint64_t bytes_out{0};
  std::uint64_t packets_in{0};
  std::uint64_t packets_out{0};
  std::uint64_t garbage_bytes{0};  // bytes that were not part of a valid packet
};

class EmulatedBus {
 public:
  //! Opens the pty and starts answering. Throws std::runtime_error (openpty, symlink).
  explicit EmulatedBus(EmulatedBusOptions options = {});
  ~EmulatedBus();
  EmulatedBus(const EmulatedBus&) = delete;
  EmulatedBus& operator=(const EmulatedBus&) = delete;

  //! What to open: the symlink when one was asked for, else the slave device.
  std::string port() const;
  //! The current slave device (/dev/pts/N).
  std::string slave_path() const;
  //! The servo that was created with `id` (throws std::out_of_range).
  EmulatedServo& servo(std::uint8_t id);
  EmulatorClock& clock() { return *clock_; }

  //! Closes the pty (the cable is pulled) and removes the symlink, as udev removes
  //! /dev/serial/by-id/... on unplug: opening the port fails until plug().
  void unplug();
  //! A new pty, the symlink re-pointed.
  void plug();
  bool plugged() const;

  //! Everything received so far (bounded by record_limit).
  std::vector<ReceivedPacket> received() const;
  void clear_received();
  EmulatedBusStats stats() const;

 private:
  void open_pty();
  void close_pty();
  void serve();
  // One instruction packet, answered as the servos on a real bus would.
  void handle(const Packet& packet, std::chrono::nanoseconds now);
  void handle_ping(const Packet& packet, std::chrono::nanoseconds now);
  void answer_ping(EmulatedServo& servo, std::chrono::nanoseconds now);
  void handle_read(const Packet& packet, std::chrono::nanoseconds now);
  void handle_write(const Packet& packet, std::chrono::nanoseconds now);
  void handle_reboot(const Packet& packet, std::chrono::nanoseconds now);
  void handle_sync_read(const Packet& packet, std::chrono::nanoseconds now);  // also Fast
  void answer_sync_read(const std::vector<EmulatedServo*>& listed, std::uint16_t address,
                        std::uint16_t length, std::chrono::nanoseconds now);
  void answer_fast_sync_read(const std::vector<EmulatedServo*>& listed, std::uint16_t address,
                             std::uint16_t length, std::chrono::nanoseconds now);
  void handle_sync_write(const Packet& packet, std::chrono::nanoseconds now);
  void handle_bulk_read(const Packet& packet, std::chrono::nanoseconds now);
  void handle_unsupported(const Packet& packet, std::chrono::nanoseconds now);
  // The servo a unicast packet is for, its instruction noted (Bus Watchdog); null for a
  // broadcast or when no servo answers to the ID.
  EmulatedServo* addressed_servo(const Packet& packet, std::chrono::nanoseconds now);
  EmulatedServo* find(std::uint8_t id);
  void send(const Bytes& bytes);
  void reply_after(EmulatedServo& servo, std::chrono::nanoseconds received, const Bytes& bytes);
  bool baud_matches(const EmulatedServo& servo) const;

  EmulatedBusOptions options_;
  std::shared_ptr<EmulatorClock> clock_;
  std::vector<std::unique_ptr<EmulatedServo>> servos_;
  std::map<std::uint8_t, EmulatedServo*> by_creation_id_;

  mutable std::mutex pty_mutex_;
  int master_{-1};
  int slave_keepalive_{-1};  // keeps the pty alive between opens by the program under test
  std::string slave_path_;
  std::atomic<int> line_baud_{0};

  PacketParser parser_;
  mutable std::mutex record_mutex_;
  std::deque<ReceivedPacket> received_;
  EmulatedBusStats stats_;

  std::atomic<bool> stop_{false};
  std::thread thread_;
};

}  // namespace duo::hardware_bridge
