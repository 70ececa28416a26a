#include "mcap_count.hpp"

#include <cstdint>
#include <cstring>
#include <fstream>
#include <iterator>
#include <stdexcept>
#include <vector>

namespace duo::test::network {
namespace {

constexpr char kMagic[] = "\x89MCAP0\r\n";
constexpr std::uint8_t kFooter = 0x02, kChannel = 0x04, kMessage = 0x05;

template <typename T>
T read_le(const std::vector<char>& b, std::size_t at) {
  if (at + sizeof(T) > b.size()) throw std::runtime_error("MCAP record cut short");
  T v{};
  std::memcpy(&v, b.data() + at, sizeof(T));  // MCAP is little endian, as this machine
  return v;
}

}  // namespace

std::map<std::string, std::vector<std::uint64_t>> publish_times(const std::filesystem::path& file) {
  std::ifstream in(file, std::ios::binary);
  const std::vector<char> b((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  if (b.size() < 8 || std::memcmp(b.data(), kMagic, 8) != 0) {
    throw std::runtime_error(file.string() + ": not an MCAP file");
  }
  std::map<std::uint16_t, std::string> topics;
  std::map<std::string, std::vector<std::uint64_t>> times;
  for (std::size_t at = 8; at + 9 <= b.size();) {
    const auto op = static_cast<std::uint8_t>(b[at]);
    const auto length = read_le<std::uint64_t>(b, at + 1);
    const std::size_t body = at + 9;
    if (op == kFooter) break;
    if (op == kChannel) {
      const auto id = read_le<std::uint16_t>(b, body);
      const auto n = read_le<std::uint32_t>(b, body + 4);  // after the schema id
      topics[id] = std::string(b.data() + body + 8, n);
    } else if (op == kMessage) {
      // channel id, sequence (u32), log time, then the publish time (u64 each)
      const auto it = topics.find(read_le<std::uint16_t>(b, body));
      if (it != topics.end()) times[it->second].push_back(read_le<std::uint64_t>(b, body + 14));
    }
    at = body + length;
  }
  return times;
}

std::map<std::string, long long> count_messages(const std::filesystem::path& file) {
  std::map<std::string, long long> counts;
  for (const auto& [topic, times] : publish_times(file)) {
    counts[topic] = static_cast<long long>(times.size());
  }
  return counts;
}

}  // namespace duo::test::network
