#include "qos_policies.hpp"

namespace duo::services {

const char* policy_name(eprosima::fastdds::dds::QosPolicyId_t id) {
  namespace dds = eprosima::fastdds::dds;
  switch (id) {
    case dds::DURABILITY_QOS_POLICY_ID:
      return "durability";
    case dds::DEADLINE_QOS_POLICY_ID:
      return "deadline";
    case dds::LIVELINESS_QOS_POLICY_ID:
      return "liveliness";
    case dds::RELIABILITY_QOS_POLICY_ID:
      return "reliability";
    case dds::OWNERSHIP_QOS_POLICY_ID:
      return "ownership";
    case dds::DESTINATIONORDER_QOS_POLICY_ID:
      return "destination order";
    case dds::PARTITION_QOS_POLICY_ID:
      return "partition";
    case dds::DATAREPRESENTATION_QOS_POLICY_ID:
      return "data representation";
    case dds::DISABLEPOSITIVEACKS_QOS_POLICY_ID:
      return "disable positive acks";
    default:
      return "another policy";
  }
}

const char* rejection_reason(eprosima::fastdds::dds::SampleRejectedStatusKind kind) {
  namespace dds = eprosima::fastdds::dds;
  switch (kind) {
    case dds::REJECTED_BY_INSTANCES_LIMIT:
      return "instances limit";
    case dds::REJECTED_BY_SAMPLES_LIMIT:
      return "samples limit";
    case dds::REJECTED_BY_SAMPLES_PER_INSTANCE_LIMIT:
      return "samples per instance limit";
    default:
      return "not rejected";
  }
}

}  // namespace duo::services
