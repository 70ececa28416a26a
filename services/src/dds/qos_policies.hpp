#pragma once
// Our QoS profiles on Fast DDS's writer and reader QoS, and the names of its policies for logs.

#include <algorithm>
#include <chrono>
#include <fastdds/dds/core/policy/QosPolicies.hpp>

#include "duo/services/qos.hpp"

namespace duo::services {

//! The policy's name as a log line says it ("reliability").
const char* policy_name(eprosima::fastdds::dds::QosPolicyId_t id);

//! Sets reliability, durability, history and deadline of a DataWriterQos or DataReaderQos.
template <typename Q>
void apply_profile(Q& q, const QosProfile& p) {
  namespace dds = eprosima::fastdds::dds;
  q.reliability().kind = p.reliability == QosProfile::Reliability::kReliable
                             ? dds::RELIABLE_RELIABILITY_QOS
                             : dds::BEST_EFFORT_RELIABILITY_QOS;
  q.durability().kind = p.durability == QosProfile::Durability::kTransientLocal
                            ? dds::TRANSIENT_LOCAL_DURABILITY_QOS
                            : dds::VOLATILE_DURABILITY_QOS;
  q.history().kind = p.history == QosProfile::History::kKeepAll ? dds::KEEP_ALL_HISTORY_QOS
                                                                : dds::KEEP_LAST_HISTORY_QOS;
  q.history().depth = std::max(p.depth, 1);
  if (p.deadline) {
    q.deadline().period =
        eprosima::fastrtps::Duration_t(std::chrono::duration<double>(*p.deadline).count());
  }
}

}  // namespace duo::services
