#pragma once
// Claims a DDS domain id that no other live process on this machine holds, so that parallel
// test runs and demos never share a domain: an flock on /tmp/tetherduo-<tag>-domain-<id>.lock,
// released when the lock (or its process, even on a crash) dies.

#include <string>

namespace duo::app {

class DomainLock {
 public:
  //! Takes the first free id in [first, last], starting at `first` or, with `spread`, at a
  //! random id (so concurrent claimants rarely race for one lock file). Throws
  //! std::runtime_error naming the range when every id is taken.
  DomainLock(int first, int last, const std::string& tag, bool spread = false);
  ~DomainLock();
  DomainLock(const DomainLock&) = delete;
  DomainLock& operator=(const DomainLock&) = delete;
  int id() const { return id_; }

 private:
  int id_{-1};
  int fd_{-1};
};

}  // namespace duo::app
