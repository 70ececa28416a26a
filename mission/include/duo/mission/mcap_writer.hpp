#pragma once
// A small MCAP writer (https://mcap.dev/spec, major version 0): what rosbag2 and Foxglove
// Studio read. Debian has no MCAP library, so this writes the few records a recording needs:
// magic, Header, Schema, Channel and Message records, Data End (with the data's CRC-32), then a
// summary section (the schemas and channels again, and Statistics) with its Summary Offsets, the
// Footer (with the summary's CRC-32) and the closing magic. Unchunked and uncompressed; no message
// indexes, so a reader scans the file (every MCAP reader can). Not thread-safe: one writer per
// thread, or a lock around it (TopicRecorder holds one).

#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <map>
#include <span>
#include <string>
#include <vector>

namespace duo::mission {

//! The CRC-32 MCAP uses (zlib's: polynomial 0xEDB88320, initial and final xor 0xFFFFFFFF),
//! continued from `crc` (0 to start).
std::uint32_t crc32(std::span<const std::uint8_t> bytes, std::uint32_t crc = 0);

class McapWriter {
 public:
  //! MCAP record opcodes (the spec's).
  enum Opcode : std::uint8_t {
    kHeader = 0x01,
    kFooter = 0x02,
    kSchema = 0x03,
    kChannel = 0x04,
    kMessage = 0x05,
    kStatistics = 0x0B,
    kSummaryOffset = 0x0E,
    kDataEnd = 0x0F,
  };
  //! The 8 bytes that open and close every MCAP file.
  static constexpr std::uint8_t kMagic[8] = {0x89, 'M', 'C', 'A', 'P', 0x30, '\r', '\n'};

  McapWriter() = default;
  //! Closes the file if it is still open; an error then is logged, not thrown.
  ~McapWriter();
  McapWriter(const McapWriter&) = delete;
  McapWriter& operator=(const McapWriter&) = delete;

  //! Creates (truncates) `path` and writes the magic and the Header (profile "ros2": what
  //! rosbag2 writes). Throws std::runtime_error naming the file when it cannot be opened.
  void open(const std::filesystem::path& path, const std::string& profile = "ros2");
  bool is_open() const { return file_ != nullptr; }
  const std::filesystem::path& path() const { return path_; }

  //! A schema: `name` (e.g. "duo_msgs/msg/ControllerStatus"), `encoding` ("ros2msg"), its
  //! text. Returns its id (1, 2, ...; 0 means "no schema" in MCAP).
  std::uint16_t add_schema(const std::string& name, const std::string& encoding,
                           const std::string& text);
  //! A channel: a topic whose messages have schema `schema_id` (0: none) and are encoded as
  //! `message_encoding` ("cdr"). Returns its id (1, 2, ...).
  std::uint16_t add_channel(const std::string& topic, std::uint16_t schema_id,
                            const std::string& message_encoding,
                            const std::map<std::string, std::string>& metadata = {});
  //! One message of `channel`: its bytes as they are (for "cdr", with the 4-byte
  //! encapsulation header), when it was logged and published [ns since the Unix epoch].
  void write(std::uint16_t channel, std::uint64_t log_time_ns, std::uint64_t publish_time_ns,
             std::span<const std::uint8_t> bytes);
  //! Writes Data End, the summary, the Footer and the magic, and closes the file. Throws
  //! std::runtime_error naming the file on a write error (a full disk). Idempotent.
  void close();

  std::uint64_t message_count() const { return message_count_; }

 private:
  struct Schema {
    std::uint16_t id;
    std::string name, encoding, text;
  };
  struct Channel {
    std::uint16_t id, schema_id;
    std::string topic, message_encoding;
    std::map<std::string, std::string> metadata;
    std::uint32_t sequence{0};
    std::uint64_t messages{0};
  };

  void emit(const std::vector<std::uint8_t>& bytes);  // writes to the file, or throws
  [[noreturn]] void fail(const std::string& what);

  std::filesystem::path path_;
  std::FILE* file_{nullptr};
  std::vector<Schema> schemas_;
  std::vector<Channel> channels_;
  std::uint64_t message_count_{0};
  std::uint64_t first_log_time_{0}, last_log_time_{0};
  std::uint64_t position_{0};  // bytes written so far
  std::uint32_t data_crc_{0};  // of the bytes written before Data End
  bool data_ended_{false};
};

}  // namespace duo::mission
