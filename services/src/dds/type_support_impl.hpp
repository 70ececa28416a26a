#pragma once
// What a TypeSupportHandle holds: the Fast DDS type support of one message type.

#include <fastdds/dds/topic/TypeSupport.hpp>

#include "duo/services/type_support.hpp"

namespace duo::services {

struct TypeSupportHandle::Impl {
  eprosima::fastdds::dds::TypeSupport type;
  //! Its IDL bounds its sequences: readers keep fixed payloads of the type's maximum size and
  //! refuse larger samples (docs/middleware.md, "Bounded types").
  bool bounded{false};
};

}  // namespace duo::services
