#pragma once
// A message type's DDS type support, opaque here: what it holds (a Fast DDS TypeSupport) is
// defined in services/src, so the typed templates name a type without including Fast DDS.

#include <memory>

#include "duo/msgs/all.hpp"

namespace duo::services {

class TypeSupportHandle {
 public:
  struct Impl;  // services/src/dds/type_support_impl.hpp
  explicit TypeSupportHandle(std::shared_ptr<const Impl> impl) : impl_(std::move(impl)) {}
  const Impl& impl() const { return *impl_; }

 private:
  std::shared_ptr<const Impl> impl_;
};

//! A new type support for message type T. Defined (and explicitly instantiated for every type
//! of duo/msgs) in services/src/dds/type_support.cpp; any other T fails to link.
template <typename T>
TypeSupportHandle type_support_for();

#define DUO_MSGS_TYPE(T) extern template TypeSupportHandle type_support_for<T>();
#include "duo/msgs/types.def"
#undef DUO_MSGS_TYPE

}  // namespace duo::services
