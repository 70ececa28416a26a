#pragma once
// The type support of raw readers (RawSubscription): registered under a discovered type's
// DDS name, it does no decoding; a sample "deserialises" into a copy of its payload.
#include <string>

#include "duo/services/type_support.hpp"

namespace duo::services {

TypeSupportHandle raw_type_support(const std::string& dds_type_name);

}  // namespace duo::services
