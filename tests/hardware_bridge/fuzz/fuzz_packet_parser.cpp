// libFuzzer target: the streaming parser and the decoders on arbitrary bytes, fed in
// arbitrary splits. Besides the sanitizers' checks it asserts the parser's bookkeeping: every
// byte fed is either in a returned packet, discarded, or still buffered; every packet returned
// is whole, CRC-correct and decodes without reading past its end.

#include <cstdint>
#include <cstdlib>
#include <span>

#include "duo/hardware_bridge/crc.hpp"
#include "duo/hardware_bridge/packet_parser.hpp"

namespace hb = duo::hardware_bridge;

namespace {
void check(bool condition) {
  if (!condition) std::abort();
}
}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size == 0) return 0;
  // The first byte picks the split sizes, so one input explores one way of chunking.
  const std::size_t step = 1 + data[0] % 31;
  const std::span<const std::uint8_t> stream(data + 1, size - 1);
  hb::PacketParser parser;
  std::size_t in_packets = 0;
  for (std::size_t i = 0; i < stream.size(); i += step) {
    parser.feed(stream.subspan(i, std::min(step, stream.size() - i)));
    while (auto p = parser.next()) {
      const auto& w = p->wire;
      check(w.size() >= 10 && w.size() <= hb::kHeaderSize + hb::kMaxLength);
      check(w[0] == 0xFF && w[1] == 0xFF && w[2] == 0xFD && w[3] == 0x00);
      check(static_cast<std::size_t>(w[5] | (w[6] << 8)) + hb::kHeaderSize == w.size());
      const std::uint16_t crc = hb::crc16(std::span(w.data(), w.size() - 2));
      check(w[w.size() - 2] == (crc & 0xFF) && w[w.size() - 1] == (crc >> 8));
      check(p->params.size() <= w.size() - 10);
      check(hb::unstuff(hb::stuff(p->params)) == p->params);
      (void)hb::decode_status(*p);
      for (std::uint16_t length = 0; length < 24; ++length) {
        (void)hb::decode_fast_sync_status(*p, length);
      }
      in_packets += w.size();
    }
  }
  const auto& s = parser.stats();
  check(in_packets + s.discarded_bytes + parser.buffered() == stream.size());
  return 0;
}
