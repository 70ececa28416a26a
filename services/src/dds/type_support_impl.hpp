#pragma once
// What a TypeSupportHandle holds: the Fast DDS type support of one message type.

#include <fastdds/dds/topic/TypeSupport.hpp>

#include "duo/services/type_support.hpp"

namespace duo::services {

struct TypeSupportHandle::Impl {
  eprosima::fastdds::dds::TypeSupport type;
};

}  // namespace duo::services
