// WriterEndpoint: one DataWriter, and the listener that counts its matches and logs its QoS
// events (private to the middleware, so no public header needs Fast DDS).
#include <fastdds/rtps/common/WriteParams.h>

#include <algorithm>
#include <atomic>
#include <fastdds/dds/core/status/StatusMask.hpp>
#include <fastdds/dds/log/Log.hpp>
#include <fastdds/dds/publisher/DataWriter.hpp>
#include <fastdds/dds/publisher/DataWriterListener.hpp>
#include <fastdds/dds/publisher/Publisher.hpp>
#include <fastdds/dds/publisher/qos/DataWriterQos.hpp>
#include <stdexcept>

#include "convert.hpp"
#include "duo/services/endpoint.hpp"
#include "node_core.hpp"
#include "participant_security.hpp"
#include "qos_policies.hpp"
#include "type_support_impl.hpp"

namespace duo::services {

namespace dds = eprosima::fastdds::dds;
namespace rtps = eprosima::fastrtps::rtps;

namespace {
// How long a reliable writer being deleted waits for its readers to acknowledge what it wrote
// (docs/middleware.md, "Leaving"): a repair takes a heartbeat period (100 ms) after the reader
// has matched us; a reader that died waits out the whole of it.
constexpr std::chrono::milliseconds kLeaveTimeout{1500};
}  // namespace

class WriterEndpoint::Impl : public dds::DataWriterListener {
 public:
  Impl(std::shared_ptr<NodeCore> core, const std::string& dds_topic,
       const TypeSupportHandle::Impl& type, const QosProfile& qos)
      : core_(std::move(core)), topic_(dds_topic), qos_(qos) {
    dds_topic_ = core_->acquire_topic(dds_topic, type.type);
    dds::DataWriterQos wq = core_->publisher()->get_default_datawriter_qos();
    apply_profile(wq, qos);
    if (type.bounded) apply_bounded_limits(wq, qos);
    wq.reliable_writer_qos().times.heartbeatPeriod = eprosima::fastrtps::Duration_t(0, 100'000'000);
    writer_ = core_->publisher()->create_datawriter(dds_topic_, wq, this, dds::StatusMask::all());
    if (writer_ == nullptr) {
      core_->release_topic(dds_topic_);
      dds::Log::Flush();  // Fast DDS's lines (its own thread's) before our one line
      if (const auto refusal = endpoint_refusal(dds_topic, true); !refusal.empty()) {
        throw std::invalid_argument(refusal);
      }
      throw std::runtime_error("could not create a DDS writer on " + dds_topic);
    }
    guid_ = to_guid(writer_->guid());  // fixed for the writer's life; clients compare it often
    core_->add_local_endpoint(guid_, true);
  }

  ~Impl() override {
    // A writer matches a reader before that reader has matched the writer: the reader drops
    // what we sent it meanwhile and asks for it again on our next heartbeat. Deleting the
    // writer now would take those samples with it (a one-shot /duo/plan writer lost 2 of 60
    // plans this way, 33 of 40 when large), so wait, bounded, until every reader has them.
    if (qos_.reliability == QosProfile::Reliability::kReliable && wrote_) {
      const auto left = std::chrono::duration_cast<std::chrono::milliseconds>(
          core_->leave_deadline(kLeaveTimeout) - std::chrono::steady_clock::now());
      if (!wait_for_acknowledgments(std::max(left, std::chrono::milliseconds(0)))) {
        core_->log().warn("leaving {} before every reader acknowledged it: {}", topic_,
                          core_->describe_peers(topic_, false));
      }
    }
    core_->remove_local_endpoint(guid_);
    writer_->set_listener(nullptr);
    core_->publisher()->delete_datawriter(writer_);
    core_->release_topic(dds_topic_);
  }

  bool write(const void* sample) {
    // DDS takes a non-const pointer but only reads the sample.
    wrote_ = true;
    if (writer_->write(const_cast<void*>(sample))) return true;
    core_->log().warn("write on {} failed", topic_);
    return false;
  }

  bool write(const void* sample, const SampleId& related, SampleId* written) {
    rtps::WriteParams params;
    params.related_sample_identity(to_dds(related));
    wrote_ = true;
    if (!writer_->write(const_cast<void*>(sample), params)) {
      core_->log().warn("write on {} failed", topic_);
      return false;
    }
    if (written != nullptr) *written = to_sample_id(params.sample_identity());
    return true;
  }

  bool wait_for_acknowledgments(std::chrono::milliseconds timeout) {
    return writer_->wait_for_acknowledgments(eprosima::fastrtps::Duration_t(
               std::chrono::duration<double>(timeout).count())) == ReturnCode_t::RETCODE_OK;
  }

  void on_publication_matched(dds::DataWriter*,
                              const dds::PublicationMatchedStatus& status) override {
    matches_.on_change(to_guid(rtps::iHandle2GUID(status.last_subscription_handle)),
                       status.current_count_change > 0);
  }

  void on_offered_incompatible_qos(dds::DataWriter*,
                                   const dds::OfferedIncompatibleQosStatus& status) override {
    core_->log().warn("incompatible QoS on {}: our writer ({}) offers less {} than reader {} asks",
                      topic_, qos_.describe(), policy_name(status.last_policy_id),
                      core_->describe_peers(topic_, false));
  }

  void on_offered_deadline_missed(dds::DataWriter*,
                                  const dds::OfferedDeadlineMissedStatus& status) override {
    core_->log().warn("deadline missed on {}: our writer published nothing for {} ms ({} times)",
                      topic_, qos_.deadline ? qos_.deadline->count() : 0, status.total_count);
  }

  const std::string& topic() const { return topic_; }
  const Guid& guid() const { return guid_; }
  MatchTracker& matches() { return matches_; }

 private:
  std::shared_ptr<NodeCore> core_;
  std::string topic_;
  QosProfile qos_;
  dds::Topic* dds_topic_{nullptr};
  dds::DataWriter* writer_{nullptr};
  Guid guid_;
  MatchTracker matches_;
  std::atomic<bool> wrote_{false};  // anything to wait for when leaving
};

WriterEndpoint::WriterEndpoint(std::shared_ptr<NodeCore> core, const std::string& dds_topic,
                               const TypeSupportHandle& type, const QosProfile& qos)
    : impl_(std::make_unique<Impl>(std::move(core), dds_topic, type.impl(), qos)) {}

WriterEndpoint::~WriterEndpoint() = default;

bool WriterEndpoint::write(const void* sample) { return impl_->write(sample); }

bool WriterEndpoint::write(const void* sample, const SampleId& related, SampleId* written) {
  return impl_->write(sample, related, written);
}

const std::string& WriterEndpoint::topic() const { return impl_->topic(); }
Guid WriterEndpoint::guid() const { return impl_->guid(); }
const MatchTracker& WriterEndpoint::matches() const { return impl_->matches(); }
MatchTracker& WriterEndpoint::matches() { return impl_->matches(); }

bool WriterEndpoint::wait_for_acknowledgments(std::chrono::milliseconds timeout) {
  return impl_->wait_for_acknowledgments(timeout);
}

}  // namespace duo::services
