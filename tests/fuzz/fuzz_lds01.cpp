// Fuzzes the LDS-01 decoder: arbitrary bytes in arbitrary chunks with arbitrary arrival
// times. Besides the sanitizers' checks it asserts the decoder's bookkeeping (every byte fed
// is in a decoded packet, skipped or still buffered; the buffer never holds more than a
// packet and a byte) and that every revolution it hands on is one a localiser can use: its
// readings within what a packet may carry, its gaps within the limit, its timing finite.
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <span>

#include "duo/localizer/lds01_protocol.hpp"

namespace lds = duo::localizer;

namespace {
void check(bool condition) {
  if (!condition) std::abort();
}
}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size < 2) return 0;
  // The first byte picks the chunk size, the second the gap between arrivals, so one input
  // explores one way of splitting and timing the same stream.
  const std::size_t step = 1 + data[0] % 97;
  const double gap = data[1] * 1e-4;  // [s] 0 .. 25.5 ms between chunks
  const std::span<const std::uint8_t> stream(data + 2, size - 2);
  lds::Lds01Decoder decoder(lds::Lds01DecoderOptions{.max_missing_packets = 59});
  double now = 1.7e9;
  std::uint64_t emitted = 0;
  for (std::size_t i = 0; i < stream.size(); i += step) {
    now += gap;
    const auto out = decoder.feed(stream.subspan(i, std::min(step, stream.size() - i)), now);
    for (const auto& r : out) {
      check(r.missing_packets >= 0 && r.missing_packets <= 59);
      check(r.rpm >= lds::lds01::kMinRpm && r.rpm <= lds::lds01::kMaxRpm);
      check(std::isfinite(r.start_time) && r.start_time <= now);
      check(std::abs(r.period - 60.0 / r.rpm) < 1e-12);
      for (const auto& reading : r.readings) {
        check(reading.range >= 0 && reading.range <= lds::lds01::kMaxPlausibleRangeMm / 1000.0);
      }
    }
    emitted += out.size();
    const auto& s = decoder.stats();
    check(s.bytes_in == i + std::min(step, stream.size() - i));
    check(s.bytes_in == s.packets * lds::lds01::kPacketSize + s.bytes_skipped + decoder.buffered());
    check(decoder.buffered() <= lds::lds01::kPacketSize);
    check(s.revolutions == emitted);
  }
  decoder.reset();
  check(decoder.buffered() == 0);
  return 0;
}
