#pragma once
// Our QoS profiles on Fast DDS's writer and reader QoS, and the names of its policies for logs.

#include <algorithm>
#include <chrono>
#include <fastdds/dds/core/policy/QosPolicies.hpp>
#include <fastdds/dds/core/status/SampleRejectedStatus.hpp>

#include "duo/services/qos.hpp"

namespace duo::services {

//! The policy's name as a log line says it ("reliability").
const char* policy_name(eprosima::fastdds::dds::QosPolicyId_t id);
//! Why a reader rejected a sample, as a log line says it ("samples limit").
const char* rejection_reason(eprosima::fastdds::dds::SampleRejectedStatusKind kind);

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

//! A bounded type's writer or reader (docs/middleware.md, "Bounded types"): fixed payloads of
//! the type's maximum size, so a larger sample is refused (a reader drops it unread, a writer
//! fails to write it) rather than grown into, and only as many as the history holds plus one
//! being received (Fast DDS's default preallocates 100: of a 6.4 MB plan, 640 MB).
template <typename Q>
void apply_bounded_limits(Q& q, const QosProfile& p) {
  q.endpoint().history_memory_policy = eprosima::fastrtps::rtps::PREALLOCATED_MEMORY_MODE;
  const int samples = std::max(p.depth, 1) + 1;
  q.resource_limits().max_instances = 1;
  q.resource_limits().max_samples_per_instance = samples;
  q.resource_limits().max_samples = samples;
  q.resource_limits().allocated_samples = 1;
  q.resource_limits().extra_samples = 1;
}

}  // namespace duo::services
