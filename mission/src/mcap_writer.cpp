// The MCAP writer: each record is built in memory (opcode, uint64 length, content; integers
// little-endian, strings and byte arrays prefixed with their uint32 length) and then written.
#include "duo/mission/mcap_writer.hpp"

#include <array>
#include <cerrno>
#include <cstring>
#include <stdexcept>

#include "duo/common/log.hpp"

namespace duo::mission {

namespace {

constexpr std::array<std::uint32_t, 256> make_crc_table() {
  std::array<std::uint32_t, 256> table{};
  for (std::uint32_t i = 0; i < 256; ++i) {
    std::uint32_t c = i;
    for (int k = 0; k < 8; ++k) c = (c & 1U) != 0 ? 0xEDB88320U ^ (c >> 1) : c >> 1;
    table[i] = c;
  }
  return table;
}
constexpr auto kCrcTable = make_crc_table();

//! One record's content, then the record (opcode, length, content).
class Record {
 public:
  Record& u8(std::uint8_t v) {
    bytes_.push_back(v);
    return *this;
  }
  Record& u16(std::uint16_t v) { return little_endian(v, 2); }
  Record& u32(std::uint32_t v) { return little_endian(v, 4); }
  Record& u64(std::uint64_t v) { return little_endian(v, 8); }
  Record& string(const std::string& s) {
    u32(static_cast<std::uint32_t>(s.size()));
    bytes_.insert(bytes_.end(), s.begin(), s.end());
    return *this;
  }
  Record& raw(std::span<const std::uint8_t> b) {
    bytes_.insert(bytes_.end(), b.begin(), b.end());
    return *this;
  }
  //! A Map<string, string>: its byte length, then each key and value.
  Record& map(const std::map<std::string, std::string>& m) {
    Record entries;
    for (const auto& [k, v] : m) entries.string(k).string(v);
    u32(static_cast<std::uint32_t>(entries.bytes_.size()));
    return raw(entries.bytes_);
  }
  //! A Map<uint16, uint64> (Statistics' channel message counts).
  Record& counts(const std::map<std::uint16_t, std::uint64_t>& m) {
    u32(static_cast<std::uint32_t>(m.size() * 10));
    for (const auto& [k, v] : m) u16(k).u64(v);
    return *this;
  }
  std::vector<std::uint8_t> finish(std::uint8_t opcode) const {
    Record r;
    r.u8(opcode).u64(bytes_.size()).raw(bytes_);
    return std::move(r.bytes_);
  }

 private:
  Record& little_endian(std::uint64_t v, int n) {
    for (int i = 0; i < n; ++i) bytes_.push_back(static_cast<std::uint8_t>(v >> (8 * i)));
    return *this;
  }
  std::vector<std::uint8_t> bytes_;
};

constexpr std::size_t kMaxIds = 0xFFFF;  // ids are uint16, 0 reserved

}  // namespace

std::uint32_t crc32(std::span<const std::uint8_t> bytes, std::uint32_t crc) {
  crc = ~crc;
  for (const std::uint8_t b : bytes) crc = kCrcTable[(crc ^ b) & 0xFFU] ^ (crc >> 8);
  return ~crc;
}

McapWriter::~McapWriter() {
  try {
    close();
  } catch (const std::exception& e) {
    log::get("mcap")->error("{}", e.what());
  }
}

void McapWriter::fail(const std::string& what) {
  const int err = errno;
  if (file_ != nullptr) std::fclose(file_);
  file_ = nullptr;
  throw std::runtime_error("recording " + path_.string() + ": " + what +
                           (err != 0 ? std::string(": ") + std::strerror(err) : std::string()));
}

void McapWriter::emit(const std::vector<std::uint8_t>& bytes) {
  errno = 0;
  if (std::fwrite(bytes.data(), 1, bytes.size(), file_) != bytes.size()) fail("cannot write");
  position_ += bytes.size();
  if (!data_ended_) data_crc_ = crc32(bytes, data_crc_);
}

void McapWriter::open(const std::filesystem::path& path, const std::string& profile) {
  if (file_ != nullptr) throw std::logic_error("McapWriter::open: " + path_.string() + " is open");
  path_ = path;
  schemas_.clear();
  channels_.clear();
  message_count_ = first_log_time_ = last_log_time_ = position_ = 0;
  data_crc_ = 0;
  data_ended_ = false;
  errno = 0;
  file_ = std::fopen(path.c_str(), "wb");
  if (file_ == nullptr) fail("cannot open for writing");
  emit(std::vector<std::uint8_t>(std::begin(kMagic), std::end(kMagic)));
  emit(Record().string(profile).string("tetherduo").finish(kHeader));
}

std::uint16_t McapWriter::add_schema(const std::string& name, const std::string& encoding,
                                     const std::string& text) {
  if (file_ == nullptr) throw std::logic_error("McapWriter::add_schema: no file open");
  if (schemas_.size() >= kMaxIds)
    throw std::runtime_error("recording " + path_.string() + ": too many schemas");
  const auto id = static_cast<std::uint16_t>(schemas_.size() + 1);
  schemas_.push_back(Schema{id, name, encoding, text});
  const auto* data = reinterpret_cast<const std::uint8_t*>(text.data());
  emit(Record()
           .u16(id)
           .string(name)
           .string(encoding)
           .u32(static_cast<std::uint32_t>(text.size()))
           .raw({data, text.size()})
           .finish(kSchema));
  return id;
}

std::uint16_t McapWriter::add_channel(const std::string& topic, std::uint16_t schema_id,
                                      const std::string& message_encoding,
                                      const std::map<std::string, std::string>& metadata) {
  if (file_ == nullptr) throw std::logic_error("McapWriter::add_channel: no file open");
  if (schema_id > schemas_.size()) {
    throw std::logic_error("McapWriter::add_channel: no schema " + std::to_string(schema_id));
  }
  if (channels_.size() >= kMaxIds)
    throw std::runtime_error("recording " + path_.string() + ": too many channels");
  const auto id = static_cast<std::uint16_t>(channels_.size() + 1);
  channels_.push_back(Channel{id, schema_id, topic, message_encoding, metadata});
  emit(Record()
           .u16(id)
           .u16(schema_id)
           .string(topic)
           .string(message_encoding)
           .map(metadata)
           .finish(kChannel));
  return id;
}

void McapWriter::write(std::uint16_t channel, std::uint64_t log_time_ns,
                       std::uint64_t publish_time_ns, std::span<const std::uint8_t> bytes) {
  if (file_ == nullptr) throw std::logic_error("McapWriter::write: no file open");
  if (channel == 0 || channel > channels_.size()) {
    throw std::logic_error("McapWriter::write: no channel " + std::to_string(channel));
  }
  Channel& c = channels_[channel - 1];
  emit(Record()
           .u16(channel)
           .u32(c.sequence++)
           .u64(log_time_ns)
           .u64(publish_time_ns)
           .raw(bytes)
           .finish(kMessage));
  ++c.messages;
  if (message_count_ == 0 || log_time_ns < first_log_time_) first_log_time_ = log_time_ns;
  if (message_count_ == 0 || log_time_ns > last_log_time_) last_log_time_ = log_time_ns;
  ++message_count_;
}

void McapWriter::close() {
  if (file_ == nullptr) return;
  // Data End, with the CRC of everything before it (the opening magic and Header included, as
  // the MCAP reference writers compute it).
  data_ended_ = true;
  emit(Record().u32(data_crc_).finish(kDataEnd));

  // The summary: every schema and channel again (a reader finds them without scanning), the
  // statistics, then one Summary Offset per group of records. Its CRC covers it all and the
  // Footer up to the CRC field.
  const std::uint64_t summary_start = position_;
  std::vector<std::uint8_t> summary;
  struct Group {
    std::uint8_t opcode;
    std::uint64_t start, length;
  };
  std::vector<Group> groups;
  auto append = [&](std::uint8_t opcode, const std::vector<std::uint8_t>& record) {
    if (groups.empty() || groups.back().opcode != opcode) {
      groups.push_back(Group{opcode, summary_start + summary.size(), 0});
    }
    groups.back().length += record.size();
    summary.insert(summary.end(), record.begin(), record.end());
  };
  for (const auto& s : schemas_) {
    const auto* data = reinterpret_cast<const std::uint8_t*>(s.text.data());
    append(kSchema, Record()
                        .u16(s.id)
                        .string(s.name)
                        .string(s.encoding)
                        .u32(static_cast<std::uint32_t>(s.text.size()))
                        .raw({data, s.text.size()})
                        .finish(kSchema));
  }
  std::map<std::uint16_t, std::uint64_t> counts;
  for (const auto& c : channels_) {
    append(kChannel, Record()
                         .u16(c.id)
                         .u16(c.schema_id)
                         .string(c.topic)
                         .string(c.message_encoding)
                         .map(c.metadata)
                         .finish(kChannel));
    counts[c.id] = c.messages;
  }
  append(kStatistics, Record()
                          .u64(message_count_)
                          .u16(static_cast<std::uint16_t>(schemas_.size()))
                          .u32(static_cast<std::uint32_t>(channels_.size()))
                          .u32(0)  // attachments
                          .u32(0)  // metadata records
                          .u32(0)  // chunks
                          .u64(first_log_time_)
                          .u64(last_log_time_)
                          .counts(counts)
                          .finish(kStatistics));
  const std::uint64_t summary_offset_start = summary_start + summary.size();
  for (const auto& g : groups) {
    const auto record = Record().u8(g.opcode).u64(g.start).u64(g.length).finish(kSummaryOffset);
    summary.insert(summary.end(), record.begin(), record.end());
  }
  // The Footer: summary start, summary offset start, then the CRC of everything from the
  // summary's start up to that CRC field (the Footer's opcode and length included).
  auto footer = Record().u64(summary_start).u64(summary_offset_start).u32(0).finish(kFooter);
  std::vector<std::uint8_t> covered = summary;
  covered.insert(covered.end(), footer.begin(), footer.end() - 4);
  const std::uint32_t crc = crc32(covered);
  for (int i = 0; i < 4; ++i)
    footer[footer.size() - 4 + i] = static_cast<std::uint8_t>(crc >> (8 * i));
  emit(summary);
  emit(footer);
  emit(std::vector<std::uint8_t>(std::begin(kMagic), std::end(kMagic)));
  errno = 0;
  if (std::fflush(file_) != 0) fail("cannot write");
  std::FILE* f = file_;
  file_ = nullptr;
  errno = 0;
  if (std::fclose(f) != 0) fail("cannot close");
}

}  // namespace duo::mission
