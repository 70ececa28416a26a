#pragma once
// Every message type of idl/ for a GoogleTest typed test (EveryMessageType), and a message as
// its generated Fast DDS type support serializes it: what the tests of the messages, of
// `duo topic echo`'s decoder and of `duo topic pub`'s encoder compare against.

#include <fastdds/rtps/common/SerializedPayload.h>
#include <gtest/gtest.h>

#include <cstdint>
#include <string>
#include <vector>

#include "duo/msgs/all.hpp"
#include "duo/msgs/typesupport.hpp"

namespace duo::test {

template <typename L>
struct ToGTestTypes;
template <typename... T>
struct ToGTestTypes<msgs::TypeList<T...>> {
  using type = ::testing::Types<T...>;
};
//! TYPED_TEST_SUITE(Suite, duo::test::EveryMessageType): one test per type of idl/.
using EveryMessageType = ToGTestTypes<msgs::AllTypes>::type;

//! `m` serialized by its generated type support: the encapsulation header and the CDR body.
template <typename T>
std::vector<std::uint8_t> fast_dds_bytes(T m) {
  typename msgs::PubSubTypeOf<T>::type type;
  eprosima::fastrtps::rtps::SerializedPayload_t payload(type.getSerializedSizeProvider(&m)());
  EXPECT_TRUE(type.serialize(&m, &payload));
  return {payload.data, payload.data + payload.length};
}

//! The DDS type name of T ("geometry_msgs::msg::dds_::PoseStamped_").
template <typename T>
std::string dds_type_name() {
  return typename msgs::PubSubTypeOf<T>::type().getName();
}

}  // namespace duo::test
