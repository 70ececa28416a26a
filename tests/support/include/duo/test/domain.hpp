#pragma once
// Each test runs on a DDS domain of its own, so tests running in parallel never cross.

namespace duo::test {

//! Claims a DDS domain id no other live test process holds (an flock on
//! /tmp/tetherduo-test-domain-<id>.lock, released when the lease dies, also on a crash).
class DomainLease {
 public:
  DomainLease();
  ~DomainLease();
  DomainLease(const DomainLease&) = delete;
  DomainLease& operator=(const DomainLease&) = delete;
  int id() const { return id_; }

 private:
  int id_{-1};
  int fd_{-1};
};

}  // namespace duo::test
