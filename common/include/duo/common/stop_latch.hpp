#pragma once
// The latched /duo/stop of one robot, without DDS (docs/control.md, "The latched stop").
//
// Every bridge and controller keeps one. A Stop command is addressed to every robot
// (robot "") or to one; the latch applies those addressed to its robot, and of those the
// newest by stamp decides: a command older than (or as old as) the one that decided the
// state changes nothing, so the same command heard twice (two readers, a relay of it) or an
// old one arriving late is harmless.
//
// Relays: whenever a holder's latch changes state it re-publishes the deciding command with
// the original stamp, `who` its own name and `why` "relay of <original who>: <original why>"
// (relay_of()). A relay of a relay names the original sender, never the chain; origin()
// unwraps either form, so a process that heard only a relay reports the same reason as one
// that heard the operator.

#include <cstdint>
#include <optional>
#include <string>

namespace duo::common {

//! One /duo/stop sample, as the latch sees it.
struct StopCommand {
  std::int64_t stamp_ns{0};  // the sender's wall clock at the write (the deciding order)
  std::string who;
  std::string why;
  bool engage{false};  // true: stop until released; false: release
  std::string robot;   // "": every robot; else only this robot

  bool operator==(const StopCommand&) const = default;
};

//! The original sender of a command: who and why with a relay unwrapped.
struct StopOrigin {
  std::string who;
  std::string why;
};

//! The relay a holder named `relayer` publishes for `deciding`: the same stamp and engage,
//! robot `robot` (the relayer's), who `relayer`, why "relay of <origin who>: <origin why>".
StopCommand relay_of(const StopCommand& deciding, const std::string& relayer,
                     const std::string& robot);
//! Who and why of the command's original sender (unwrapping relay_of()'s `why`).
StopOrigin origin(const StopCommand& command);

class StopLatch {
 public:
  //! The latch of robot `robot` (e.g. "left"); `self` is the holder's own relay name
  //! (e.g. "bridge-left"), whose own relays it ignores.
  StopLatch(std::string robot, std::string self);

  //! Applies `command`. True when it changed the state (engaged <-> released); a newer command
  //! of the same state still becomes the deciding one (returns false).
  bool apply(const StopCommand& command);

  bool engaged() const { return engaged_; }
  //! The command that set the current state; none before the first applied command.
  const std::optional<StopCommand>& deciding() const { return deciding_; }
  //! "stop from <who>: <why>" (the original sender's) while engaged; "" when released.
  std::string reason() const;
  //! The relay to publish now: of the deciding command, from this holder (none before any).
  std::optional<StopCommand> relay() const;

  const std::string& robot() const { return robot_; }
  const std::string& self() const { return self_; }

 private:
  std::string robot_;
  std::string self_;
  bool engaged_{false};
  std::optional<StopCommand> deciding_;
};

}  // namespace duo::common
