#include "raw_type_support.hpp"

#include <fastdds/dds/topic/TopicDataType.hpp>

#include "duo/services/raw_subscription.hpp"
#include "type_support_impl.hpp"

namespace duo::services {

namespace {

namespace dds = eprosima::fastdds::dds;
namespace rtps = eprosima::fastrtps::rtps;

//! Copies payloads in and out, whole: the 4-byte encapsulation header and the CDR body.
class RawPubSubType : public dds::TopicDataType {
 public:
  explicit RawPubSubType(const std::string& name) {
    setName(name.c_str());
    // The initial size of the reader's payload buffers; Fast DDS grows one for a larger
    // sample (its default memory policy reallocates), so this is no limit.
    m_typeSize = 1024;
    m_isGetKeyDefined = false;
  }

  bool serialize(void* data, rtps::SerializedPayload_t* payload) override {
    const auto& bytes = static_cast<RawSample*>(data)->bytes;
    if (bytes.size() > payload->max_size) return false;
    std::copy(bytes.begin(), bytes.end(), payload->data);
    payload->length = static_cast<std::uint32_t>(bytes.size());
    return true;
  }

  bool deserialize(rtps::SerializedPayload_t* payload, void* data) override {
    auto& bytes = static_cast<RawSample*>(data)->bytes;
    bytes.assign(payload->data, payload->data + payload->length);
    return true;
  }

  std::function<std::uint32_t()> getSerializedSizeProvider(void* data) override {
    return
        [data] { return static_cast<std::uint32_t>(static_cast<RawSample*>(data)->bytes.size()); };
  }

  void* createData() override { return new RawSample(); }
  void deleteData(void* data) override { delete static_cast<RawSample*>(data); }
  bool getKey(void*, rtps::InstanceHandle_t*, bool) override { return false; }
};

}  // namespace

TypeSupportHandle raw_type_support(const std::string& dds_type_name) {
  return TypeSupportHandle(std::make_shared<const TypeSupportHandle::Impl>(
      TypeSupportHandle::Impl{dds::TypeSupport(new RawPubSubType(dds_type_name)), false}));
}

}  // namespace duo::services
