// The one place that maps a message type to its Fast DDS type support (the generated
// PubSubType), instantiated for every type of duo/msgs, so that the typed templates in our
// public headers need no Fast DDS header.
#include "duo/services/type_support.hpp"

#include "duo/msgs/typesupport.hpp"
#include "type_support_impl.hpp"

namespace duo::services {

template <typename T>
TypeSupportHandle type_support_for() {
  return TypeSupportHandle(std::make_shared<const TypeSupportHandle::Impl>(TypeSupportHandle::Impl{
      eprosima::fastdds::dds::TypeSupport(new typename msgs::PubSubTypeOf<T>::type())}));
}

#define DUO_MSGS_TYPE(T) template TypeSupportHandle type_support_for<T>();
#include "duo/msgs/types.def"
#undef DUO_MSGS_TYPE

}  // namespace duo::services
