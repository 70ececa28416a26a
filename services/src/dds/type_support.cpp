// The one place that maps a message type to its Fast DDS type support (the generated
// PubSubType), instantiated for every type of duo/msgs, so that the typed templates in our
// public headers need no Fast DDS header.
#include "duo/services/type_support.hpp"

#include "duo/msgs/typesupport.hpp"
#include "type_support_impl.hpp"

namespace duo::services {

namespace {
// fastddsgen counts every unbounded string of a type as 255 bytes in its maximum size; a bounded
// type's fixed payload gets this much more, so that its strings may be longer in all (a long
// status reason) without the sample being refused as oversize.
constexpr std::uint32_t kStringSlack = 4096;
}  // namespace

template <typename T>
TypeSupportHandle type_support_for() {
  using Traits = msgs::PubSubTypeOf<T>;
  auto* type = new typename Traits::type();
  if (Traits::bounded) type->m_typeSize += kStringSlack;
  return TypeSupportHandle(std::make_shared<const TypeSupportHandle::Impl>(
      TypeSupportHandle::Impl{eprosima::fastdds::dds::TypeSupport(type), Traits::bounded}));
}

#define DUO_MSGS_TYPE(T) template TypeSupportHandle type_support_for<T>();
#include "duo/msgs/types.def"
#undef DUO_MSGS_TYPE

}  // namespace duo::services
