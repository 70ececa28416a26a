#pragma once
// What Fast DDS drops for size, logged with the topic (private to the middleware).
//
// A reader of a bounded type (docs/middleware.md, "Bounded types") keeps fixed-size payloads
// (PREALLOCATED_MEMORY_MODE): Fast DDS 2.9 refuses a larger sample at its first fragment,
// before allocating anything, and acknowledges it as irrelevant so the writer stops resending.
// It tells no listener: its only trace is its own log line ("Change payload size of 'N' bytes
// is larger than the history payload size of 'M' bytes..."), which names no topic. Our readers
// register their payload size M here, and a Fast DDS log consumer turns each such line into one
// spdlog warning naming the topics whose readers have that size.

#include <cstdint>
#include <string>

namespace duo::services {

class OversizeLog {
 public:
  //! A reader on `topic` refuses samples over `payload_max` bytes (the first call installs the
  //! Fast DDS log consumer).
  static void add(std::uint32_t payload_max, const std::string& topic);
  static void remove(std::uint32_t payload_max, const std::string& topic);
  //! "dropped a sample of 64000123 bytes on rt/duo/plan ...", or "" when `message` is not
  //! Fast DDS's oversize refusal (or names no size of ours): what the consumer logs.
  static std::string describe(const std::string& message);
};

}  // namespace duo::services
