#pragma once
// Our identities (duo/services/identity.hpp) to and from Fast DDS's, byte for byte.

#include <fastdds/rtps/common/Guid.h>
#include <fastdds/rtps/common/SampleIdentity.h>

#include <algorithm>

#include "duo/services/identity.hpp"

namespace duo::services {

inline Guid to_guid(const eprosima::fastrtps::rtps::GUID_t& g) {
  using Prefix = eprosima::fastrtps::rtps::GuidPrefix_t;
  static_assert(Prefix::size + eprosima::fastrtps::rtps::EntityId_t::size == sizeof(Guid::bytes));
  Guid out;
  std::copy_n(g.guidPrefix.value, Prefix::size, out.bytes.begin());
  std::copy_n(g.entityId.value, eprosima::fastrtps::rtps::EntityId_t::size,
              out.bytes.begin() + Prefix::size);
  return out;
}

inline eprosima::fastrtps::rtps::GUID_t to_dds(const Guid& g) {
  using Prefix = eprosima::fastrtps::rtps::GuidPrefix_t;
  eprosima::fastrtps::rtps::GUID_t out;
  std::copy_n(g.bytes.begin(), Prefix::size, out.guidPrefix.value);
  std::copy_n(g.bytes.begin() + Prefix::size, eprosima::fastrtps::rtps::EntityId_t::size,
              out.entityId.value);
  return out;
}

inline SampleId to_sample_id(const eprosima::fastrtps::rtps::SampleIdentity& s) {
  return {to_guid(s.writer_guid()), s.sequence_number().to64long()};
}

inline eprosima::fastrtps::rtps::SampleIdentity to_dds(const SampleId& s) {
  eprosima::fastrtps::rtps::SampleIdentity out;
  out.writer_guid(to_dds(s.writer));
  out.sequence_number(eprosima::fastrtps::rtps::SequenceNumber_t(s.sequence));
  return out;
}

}  // namespace duo::services
