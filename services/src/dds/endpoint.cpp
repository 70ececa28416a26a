#include "duo/services/endpoint.hpp"

#include <stdexcept>

#include <fastdds/dds/publisher/Publisher.hpp>
#include <fastdds/dds/publisher/qos/DataWriterQos.hpp>
#include <fastdds/dds/subscriber/Subscriber.hpp>
#include <fastdds/dds/subscriber/qos/DataReaderQos.hpp>

#include "node_core.hpp"

namespace duo::services {

namespace dds = eprosima::fastdds::dds;
namespace rtps = eprosima::fastrtps::rtps;

namespace {

const char* policy_name(dds::QosPolicyId_t id) {
  switch (id) {
    case dds::DURABILITY_QOS_POLICY_ID: return "durability";
    case dds::DEADLINE_QOS_POLICY_ID: return "deadline";
    case dds::LIVELINESS_QOS_POLICY_ID: return "liveliness";
    case dds::RELIABILITY_QOS_POLICY_ID: return "reliability";
    case dds::OWNERSHIP_QOS_POLICY_ID: return "ownership";
    case dds::DESTINATIONORDER_QOS_POLICY_ID: return "destination order";
    case dds::PARTITION_QOS_POLICY_ID: return "partition";
    case dds::DATAREPRESENTATION_QOS_POLICY_ID: return "data representation";
    case dds::DISABLEPOSITIVEACKS_QOS_POLICY_ID: return "disable positive acks";
    default: return "another policy";
  }
}

template <typename Q>
void apply_common(Q& q, const QosProfile& p) {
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
    q.deadline().period = eprosima::fastrtps::Duration_t(
        std::chrono::duration<double>(*p.deadline).count());
  }
}

}  // namespace

// --- MatchTracker ---------------------------------------------------------------------------

void MatchTracker::on_change(const rtps::GUID_t& peer, bool matched) {
  std::function<void(std::size_t)> notify;
  std::size_t n = 0;
  {
    std::lock_guard lock(mutex_);
    if (matched) {
      peers_.insert(peer);
    } else {
      peers_.erase(peer);
    }
    n = peers_.size();
    notify = on_change_;
  }
  cv_.notify_all();
  if (notify) notify(n);
}

std::size_t MatchTracker::count() const {
  std::lock_guard lock(mutex_);
  return peers_.size();
}

bool MatchTracker::has(const rtps::GUID_t& peer) const {
  std::lock_guard lock(mutex_);
  return peers_.count(peer) > 0;
}

bool MatchTracker::wait_for(std::size_t n, std::chrono::milliseconds timeout) const {
  std::unique_lock lock(mutex_);
  return cv_.wait_for(lock, timeout, [&] { return peers_.size() >= n; });
}

bool MatchTracker::wait_for_peer(const rtps::GUID_t& peer,
                                 std::chrono::milliseconds timeout) const {
  std::unique_lock lock(mutex_);
  return cv_.wait_for(lock, timeout, [&] { return peers_.count(peer) > 0; });
}

void MatchTracker::set_on_change(std::function<void(std::size_t)> f) {
  std::lock_guard lock(mutex_);
  on_change_ = std::move(f);
}

// --- WriterEndpoint -------------------------------------------------------------------------

WriterEndpoint::WriterEndpoint(std::shared_ptr<NodeCore> core, const std::string& dds_topic,
                               dds::TypeSupport type, const QosProfile& qos)
    : core_(std::move(core)), topic_(dds_topic), qos_(qos) {
  dds_topic_ = core_->acquire_topic(dds_topic, type);
  dds::DataWriterQos wq = core_->publisher()->get_default_datawriter_qos();
  apply_common(wq, qos);
  wq.reliable_writer_qos().times.heartbeatPeriod = eprosima::fastrtps::Duration_t(0, 100'000'000);
  writer_ = core_->publisher()->create_datawriter(dds_topic_, wq, this, dds::StatusMask::all());
  if (writer_ == nullptr) {
    core_->release_topic(dds_topic_);
    throw std::runtime_error("could not create a DDS writer on " + dds_topic);
  }
}

WriterEndpoint::~WriterEndpoint() {
  writer_->set_listener(nullptr);
  core_->publisher()->delete_datawriter(writer_);
  core_->release_topic(dds_topic_);
}

bool WriterEndpoint::write(void* sample) {
  if (writer_->write(sample)) return true;
  core_->log().warn("write on {} failed", topic_);
  return false;
}

bool WriterEndpoint::write(void* sample, rtps::WriteParams& params) {
  if (writer_->write(sample, params)) return true;
  core_->log().warn("write on {} failed", topic_);
  return false;
}

rtps::GUID_t WriterEndpoint::guid() const { return writer_->guid(); }

bool WriterEndpoint::wait_for_acknowledgments(std::chrono::milliseconds timeout) {
  return writer_->wait_for_acknowledgments(
             eprosima::fastrtps::Duration_t(std::chrono::duration<double>(timeout).count())) ==
         ReturnCode_t::RETCODE_OK;
}

void WriterEndpoint::on_publication_matched(dds::DataWriter*,
                                            const dds::PublicationMatchedStatus& status) {
  matches_.on_change(rtps::iHandle2GUID(status.last_subscription_handle),
                     status.current_count_change > 0);
}

void WriterEndpoint::on_offered_incompatible_qos(dds::DataWriter*,
                                                 const dds::OfferedIncompatibleQosStatus& status) {
  core_->log().warn("incompatible QoS on {}: our writer ({}) offers less {} than reader {} asks",
                    topic_, qos_.describe(), policy_name(status.last_policy_id),
                    core_->describe_peers(topic_, false));
}

void WriterEndpoint::on_offered_deadline_missed(dds::DataWriter*,
                                                const dds::OfferedDeadlineMissedStatus& status) {
  core_->log().warn("deadline missed on {}: our writer published nothing for {} ms ({} times)",
                    topic_, qos_.deadline ? qos_.deadline->count() : 0, status.total_count);
}

// --- ReaderEndpoint -------------------------------------------------------------------------

ReaderEndpoint::ReaderEndpoint(std::shared_ptr<NodeCore> core, const std::string& dds_topic,
                               dds::TypeSupport type, const QosProfile& qos,
                               SampleHandler handler)
    : core_(std::move(core)), topic_(dds_topic), qos_(qos), type_(type),
      handler_(std::move(handler)) {
  dds_topic_ = core_->acquire_topic(dds_topic, type);
  dds::DataReaderQos rq = core_->subscriber()->get_default_datareader_qos();
  apply_common(rq, qos);
  reader_ = core_->subscriber()->create_datareader(dds_topic_, rq, this, dds::StatusMask::all());
  if (reader_ == nullptr) {
    core_->release_topic(dds_topic_);
    throw std::runtime_error("could not create a DDS reader on " + dds_topic);
  }
}

ReaderEndpoint::~ReaderEndpoint() {
  close();
  core_->subscriber()->delete_datareader(reader_);
  core_->release_topic(dds_topic_);
  if (sample_ != nullptr) type_.delete_data(sample_);
}

void ReaderEndpoint::close() {
  reader_->set_listener(nullptr);
  std::lock_guard lock(handler_mutex_);  // waits for a handler that is running
  closed_ = true;
}

rtps::GUID_t ReaderEndpoint::guid() const { return reader_->guid(); }

void ReaderEndpoint::on_data_available(dds::DataReader* reader) {
  std::lock_guard lock(handler_mutex_);
  if (closed_) return;
  if (sample_ == nullptr) sample_ = type_.create_data();  // one buffer, reused for every take
  dds::SampleInfo info;
  while (reader->take_next_sample(sample_, &info) == ReturnCode_t::RETCODE_OK) {
    if (!info.valid_data) continue;
    try {
      handler_(sample_, info);
    } catch (const std::exception& e) {
      // No exception may escape into the DDS thread.
      core_->log().error("handler of {} threw: {}", topic_, e.what());
    }
  }
}

void ReaderEndpoint::on_subscription_matched(dds::DataReader*,
                                             const dds::SubscriptionMatchedStatus& status) {
  matches_.on_change(rtps::iHandle2GUID(status.last_publication_handle),
                     status.current_count_change > 0);
}

void ReaderEndpoint::on_requested_incompatible_qos(
    dds::DataReader*, const dds::RequestedIncompatibleQosStatus& status) {
  core_->log().warn("incompatible QoS on {}: our reader ({}) asks for more {} than writer {} offers",
                    topic_, qos_.describe(), policy_name(status.last_policy_id),
                    core_->describe_peers(topic_, true));
}

void ReaderEndpoint::on_requested_deadline_missed(
    dds::DataReader*, const dds::RequestedDeadlineMissedStatus& status) {
  core_->log().warn("deadline missed on {}: no sample for {} ms from {} ({} times)", topic_,
                    qos_.deadline ? qos_.deadline->count() : 0,
                    core_->describe_peers(topic_, true), status.total_count);
}

void ReaderEndpoint::on_sample_lost(dds::DataReader*, const dds::SampleLostStatus& status) {
  core_->log().debug("{} samples lost on {}", status.total_count_change, topic_);
}

}  // namespace duo::services
