#pragma once
// Reads a serialized sample of one of our types into a Value (value.hpp), by its Schema: what
// `duo topic echo` does with the bytes a raw subscription hands it. The layout is what Fast DDS
// 2.9 (Fast CDR 1.x) writes: a 4-byte encapsulation header (CDR big or little endian), then
// XCDR1 plain CDR. DDS-free.

#include <cstddef>
#include <cstdint>
#include <span>
#include <stdexcept>
#include <string>

#include "duo/message/schema.hpp"
#include "duo/message/value.hpp"

namespace duo::message {

//! A sample that is not a valid serialization of its schema. what() names the field first:
//! "pose.header.frame_id: the string's 4000 bytes run past the sample's end (at byte 36 of 40)".
class DecodeError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

//! Decodes `cdr` (header and body, as on the wire) as a message of `schema`. At most 3 bytes may
//! follow the last field (padding to 4, as some writers add); `used`, when given, is set to the
//! bytes the fields took, header included. Throws DecodeError; never reads out of `cdr`, and never
//! allocates for more elements than the sample's remaining bytes could hold.
Value decode(const Schema& schema, std::span<const std::uint8_t> cdr, std::size_t* used = nullptr);

}  // namespace duo::message
