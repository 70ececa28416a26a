#pragma once
// Keystores for the tests of DDS Security on our programs, made once per test binary by
// `duo security`, in a temporary folder: ours, another lab's (another CA), and the identities
// an intruder could hold.

#include <filesystem>
#include <string>

namespace duo::test {

struct TestKeystores {
  std::filesystem::path ours;    // every standard identity of one keystore
  std::filesystem::path theirs;  // another keystore: the same names, other CAs
  //! Our monitor's certificate and key, with permissions it wrote itself: the other keystore's
  //! permissions CA signed a grant for CN=monitor with controller-left's rights (wheel torque).
  std::filesystem::path forged;  // a keystore folder with enclaves/monitor
  //! Our monitor with permissions our permissions CA signed, which grant wheel torque and poses
  //! only on `other_domain`: valid on this domain, where they lack those topics.
  std::filesystem::path other_domain_grant;  // a keystore folder with enclaves/monitor
  int other_domain{0};
};

//! Made on first use (`duo security create-keystore` twice, then the intruders' identities);
//! throws std::runtime_error with the failing command's stderr.
const TestKeystores& test_keystores();

}  // namespace duo::test
