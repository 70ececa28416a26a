// ReaderEndpoint: one DataReader, and the listener that takes its samples, counts its matches
// and logs its QoS events (private to the middleware, so no public header needs Fast DDS).
#include <fastdds/dds/core/status/StatusMask.hpp>
#include <fastdds/dds/log/Log.hpp>
#include <fastdds/dds/subscriber/DataReader.hpp>
#include <fastdds/dds/subscriber/DataReaderListener.hpp>
#include <fastdds/dds/subscriber/SampleInfo.hpp>
#include <fastdds/dds/subscriber/Subscriber.hpp>
#include <fastdds/dds/subscriber/qos/DataReaderQos.hpp>
#include <mutex>
#include <stdexcept>

#include "convert.hpp"
#include "duo/services/endpoint.hpp"
#include "node_core.hpp"
#include "oversize_log.hpp"
#include "participant_security.hpp"
#include "qos_policies.hpp"
#include "type_support_impl.hpp"

namespace duo::services {

namespace dds = eprosima::fastdds::dds;
namespace rtps = eprosima::fastrtps::rtps;

class ReaderEndpoint::Impl : public dds::DataReaderListener {
 public:
  Impl(std::shared_ptr<NodeCore> core, const std::string& dds_topic,
       const TypeSupportHandle::Impl& type, const QosProfile& qos, SampleHandler handler)
      : core_(std::move(core)),
        topic_(dds_topic),
        qos_(qos),
        type_(type.type),
        handler_(std::move(handler)) {
    dds_topic_ = core_->acquire_topic(dds_topic, type_);
    dds::DataReaderQos rq = core_->subscriber()->get_default_datareader_qos();
    apply_profile(rq, qos);
    if (type.bounded) {
      apply_bounded_limits(rq, qos);
      // Fast DDS's reader history holds payloads of the type's size + 3 (alignment).
      payload_max_ = type_->m_typeSize + 3;
      OversizeLog::add(payload_max_, topic_);
    }
    reader_ = core_->subscriber()->create_datareader(dds_topic_, rq, this, dds::StatusMask::all());
    if (reader_ == nullptr) {
      if (payload_max_ != 0) OversizeLog::remove(payload_max_, topic_);
      core_->release_topic(dds_topic_);
      dds::Log::Flush();  // Fast DDS's lines (its own thread's) before our one line
      if (const auto refusal = endpoint_refusal(dds_topic, false); !refusal.empty()) {
        throw std::invalid_argument(refusal);
      }
      throw std::runtime_error("could not create a DDS reader on " + dds_topic);
    }
    guid_ = to_guid(reader_->guid());
    core_->add_local_endpoint(guid_, false);
  }

  ~Impl() override {
    close();
    core_->remove_local_endpoint(guid_);
    if (payload_max_ != 0) OversizeLog::remove(payload_max_, topic_);
    core_->subscriber()->delete_datareader(reader_);
    core_->release_topic(dds_topic_);
    if (sample_ != nullptr) type_.delete_data(sample_);
  }

  void close() {
    reader_->set_listener(nullptr);
    std::lock_guard lock(handler_mutex_);  // waits for a handler that is running
    closed_ = true;
  }

  void on_data_available(dds::DataReader* reader) override {
    std::lock_guard lock(handler_mutex_);
    if (closed_) return;
    if (sample_ == nullptr) sample_ = type_.create_data();  // one buffer, reused for every take
    dds::SampleInfo info;
    // Fast DDS drops a sample that does not deserialise (a sequence over its IDL bound: see
    // cmake/RunFastddsgen.cmake) without a word: count what there was against what we took.
    const std::uint64_t unread = reader->get_unread_count();
    std::uint64_t taken = 0;
    while (reader->take_next_sample(sample_, &info) == ReturnCode_t::RETCODE_OK) {
      ++taken;
      if (!info.valid_data) continue;
      try {
        const std::int64_t source_ns =
            info.source_timestamp == rtps::c_RTPSTimeInvalid ? 0 : info.source_timestamp.to_ns();
        handler_(sample_, SampleMeta{to_sample_id(info.sample_identity),
                                     to_sample_id(info.related_sample_identity), source_ns});
      } catch (const std::exception& e) {
        // No exception may escape into the DDS thread.
        core_->log().error("handler of {} threw: {}", topic_, e.what());
      }
    }
    if (taken < unread) {
      core_->log().warn(
          "dropped {} sample(s) on {} that do not deserialise (a sequence over its "
          "bound?) from {}",
          unread - taken, topic_, core_->describe_peers(topic_, true));
    }
  }

  void on_subscription_matched(dds::DataReader*,
                               const dds::SubscriptionMatchedStatus& status) override {
    matches_.on_change(to_guid(rtps::iHandle2GUID(status.last_publication_handle)),
                       status.current_count_change > 0);
  }

  void on_requested_incompatible_qos(dds::DataReader*,
                                     const dds::RequestedIncompatibleQosStatus& status) override {
    core_->log().warn(
        "incompatible QoS on {}: our reader ({}) asks for more {} than writer {} offers", topic_,
        qos_.describe(), policy_name(status.last_policy_id), core_->describe_peers(topic_, true));
  }

  void on_requested_deadline_missed(dds::DataReader*,
                                    const dds::RequestedDeadlineMissedStatus& status) override {
    core_->log().warn("deadline missed on {}: no sample for {} ms from {} ({} times)", topic_,
                      qos_.deadline ? qos_.deadline->count() : 0,
                      core_->describe_peers(topic_, true), status.total_count);
  }

  void on_sample_lost(dds::DataReader*, const dds::SampleLostStatus& status) override {
    core_->log().debug("{} samples lost on {}", status.total_count_change, topic_);
  }

  void on_sample_rejected(dds::DataReader*, const dds::SampleRejectedStatus& status) override {
    core_->log().warn("{} sample(s) rejected on {} ({}; {} in all)", status.total_count_change,
                      topic_, rejection_reason(status.last_reason), status.total_count);
  }

  const std::string& topic() const { return topic_; }
  const Guid& guid() const { return guid_; }
  MatchTracker& matches() { return matches_; }

 private:
  std::shared_ptr<NodeCore> core_;
  std::string topic_;
  QosProfile qos_;
  dds::TypeSupport type_;
  dds::Topic* dds_topic_{nullptr};
  dds::DataReader* reader_{nullptr};
  Guid guid_;
  std::uint32_t payload_max_{0};  // a bounded type's fixed payload size, registered for logs
  SampleHandler handler_;
  void* sample_{nullptr};     // the take buffer, guarded by handler_mutex_
  std::mutex handler_mutex_;  // held while a handler runs, so close() waits for it
  bool closed_{false};
  MatchTracker matches_;
};

ReaderEndpoint::ReaderEndpoint(std::shared_ptr<NodeCore> core, const std::string& dds_topic,
                               const TypeSupportHandle& type, const QosProfile& qos,
                               SampleHandler handler)
    : impl_(std::make_unique<Impl>(std::move(core), dds_topic, type.impl(), qos,
                                   std::move(handler))) {}

ReaderEndpoint::~ReaderEndpoint() = default;

const std::string& ReaderEndpoint::topic() const { return impl_->topic(); }
Guid ReaderEndpoint::guid() const { return impl_->guid(); }
const MatchTracker& ReaderEndpoint::matches() const { return impl_->matches(); }
MatchTracker& ReaderEndpoint::matches() { return impl_->matches(); }
void ReaderEndpoint::close() { impl_->close(); }

}  // namespace duo::services
