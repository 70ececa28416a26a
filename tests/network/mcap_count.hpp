#pragma once
// How many messages an MCAP file (docs/middleware.md, "Recording") holds per topic: what a
// mission's recording says the laptop heard.

#include <cstdint>
#include <filesystem>
#include <map>
#include <string>
#include <vector>

namespace duo::test::network {

//! Messages per channel topic, read record by record from the data section. Throws
//! std::runtime_error for a file that is not MCAP.
std::map<std::string, long long> count_messages(const std::filesystem::path& file);

//! Every message's publish time (the sample's source time, ns) per channel topic, in file order.
std::map<std::string, std::vector<std::uint64_t>> publish_times(const std::filesystem::path& file);

}  // namespace duo::test::network
