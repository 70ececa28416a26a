#pragma once
// Each test runs on a DDS domain of its own, so tests running in parallel never cross.

#include "duo/common/domain_lock.hpp"

namespace duo::test {

//! A domain id in [100, 230] no other live test process holds (the demo takes 10-99).
class DomainLease : public app::DomainLock {
 public:
  DomainLease() : app::DomainLock(100, 230, "test", /*spread=*/true) {}
};

}  // namespace duo::test
