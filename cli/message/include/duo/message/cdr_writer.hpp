#pragma once
// A message Value (value.hpp) serialised as Fast DDS 2.9's generated type support writes it, so
// `duo topic pub` can publish any type of ours through a raw writer. DDS-free.
//
// Layout (plain CDR, XCDR1, little endian): the 4-byte encapsulation header {0, 1, 0, 0}
// (CDR_LE, no options), then the body: each primitive aligned to its size (at most 8) from the
// body's start; bool, byte, char, int8 and uint8 one byte; a string its uint32 length counting
// the NUL, its bytes and the NUL; a sequence its uint32 count, then its elements; an array its
// elements only; a nested message inline. Nothing pads the end: Fast DDS 2.9's serialize ends
// the payload where the last field ends (the RTPS layer then pads what goes on the wire to a
// multiple of 4 with zeros, this payload as a typed writer's, so readers see up to 3 more).

#include <cstdint>
#include <stdexcept>
#include <vector>

#include "duo/message/schema.hpp"
#include "duo/message/value.hpp"

namespace duo::message {

//! What encode() refuses: a value that does not fit its schema (a bounded sequence longer than
//! its bound, an array not at its length, a value of the wrong kind). The text names the path,
//! e.g. "delta_x: 5 elements, at most 4".
class EncodeError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

//! The serialized payload of `value`, a message of `schema`: encapsulation header and body.
//! Throws EncodeError when the value does not fit the schema.
std::vector<std::uint8_t> encode(const Schema& schema, const Value& value);

}  // namespace duo::message
