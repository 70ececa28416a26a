#pragma once
// The untyped DDS endpoints under Publisher<T>, Subscription<T> and the services: each owns one
// DataWriter or DataReader, logs its QoS events, and counts its matches.

#include <atomic>
#include <chrono>
#include <condition_variable>
#include <functional>
#include <memory>
#include <mutex>
#include <set>
#include <string>

#include <fastdds/dds/core/status/StatusMask.hpp>
#include <fastdds/dds/publisher/DataWriter.hpp>
#include <fastdds/dds/publisher/DataWriterListener.hpp>
#include <fastdds/dds/subscriber/DataReader.hpp>
#include <fastdds/dds/subscriber/DataReaderListener.hpp>
#include <fastdds/dds/subscriber/SampleInfo.hpp>
#include <fastdds/dds/topic/TypeSupport.hpp>
#include <fastdds/rtps/common/Guid.h>
#include <fastdds/rtps/common/SampleIdentity.h>
#include <fastdds/rtps/common/WriteParams.h>

#include "duo/services/qos.hpp"

namespace duo::services {

class NodeCore;

//! Counts matched peers and lets a thread wait for a count, with a deadline.
class MatchTracker {
 public:
  void on_change(const eprosima::fastrtps::rtps::GUID_t& peer, bool matched);
  std::size_t count() const;
  bool has(const eprosima::fastrtps::rtps::GUID_t& peer) const;
  bool wait_for(std::size_t n, std::chrono::milliseconds timeout) const;
  bool wait_for_peer(const eprosima::fastrtps::rtps::GUID_t& peer,
                     std::chrono::milliseconds timeout) const;
  void set_on_change(std::function<void(std::size_t)> f);

 private:
  mutable std::mutex mutex_;
  mutable std::condition_variable cv_;
  std::set<eprosima::fastrtps::rtps::GUID_t> peers_;
  std::function<void(std::size_t)> on_change_;
};

class WriterEndpoint : public eprosima::fastdds::dds::DataWriterListener {
 public:
  WriterEndpoint(std::shared_ptr<NodeCore> core, const std::string& dds_topic,
                 eprosima::fastdds::dds::TypeSupport type, const QosProfile& qos);
  ~WriterEndpoint() override;
  WriterEndpoint(const WriterEndpoint&) = delete;
  WriterEndpoint& operator=(const WriterEndpoint&) = delete;

  //! Writes one sample; false when DDS refused it (logged).
  bool write(void* sample);
  bool write(void* sample, eprosima::fastrtps::rtps::WriteParams& params);
  const std::string& topic() const { return topic_; }
  eprosima::fastrtps::rtps::GUID_t guid() const;
  const MatchTracker& matches() const { return matches_; }
  MatchTracker& matches() { return matches_; }
  //! Blocks until every reliable reader has acknowledged what was written (or the timeout):
  //! a process that is about to leave calls it so its last samples are not lost with it.
  bool wait_for_acknowledgments(std::chrono::milliseconds timeout);

  void on_publication_matched(eprosima::fastdds::dds::DataWriter*,
                              const eprosima::fastdds::dds::PublicationMatchedStatus&) override;
  void on_offered_incompatible_qos(eprosima::fastdds::dds::DataWriter*,
                                   const eprosima::fastdds::dds::OfferedIncompatibleQosStatus&)
      override;
  void on_offered_deadline_missed(eprosima::fastdds::dds::DataWriter*,
                                  const eprosima::fastdds::dds::OfferedDeadlineMissedStatus&)
      override;

 private:
  std::shared_ptr<NodeCore> core_;
  std::string topic_;
  QosProfile qos_;
  eprosima::fastdds::dds::Topic* dds_topic_{nullptr};
  eprosima::fastdds::dds::DataWriter* writer_{nullptr};
  MatchTracker matches_;
};

class ReaderEndpoint : public eprosima::fastdds::dds::DataReaderListener {
 public:
  //! Called on a DDS thread with each valid sample (as the type's buffer) and its info.
  using SampleHandler = std::function<void(void* sample, const eprosima::fastdds::dds::SampleInfo&)>;

  ReaderEndpoint(std::shared_ptr<NodeCore> core, const std::string& dds_topic,
                 eprosima::fastdds::dds::TypeSupport type, const QosProfile& qos,
                 SampleHandler handler);
  ~ReaderEndpoint() override;
  ReaderEndpoint(const ReaderEndpoint&) = delete;
  ReaderEndpoint& operator=(const ReaderEndpoint&) = delete;

  const std::string& topic() const { return topic_; }
  eprosima::fastrtps::rtps::GUID_t guid() const;
  const MatchTracker& matches() const { return matches_; }
  MatchTracker& matches() { return matches_; }
  //! Detaches the listener so no handler runs after this returns.
  void close();

  void on_data_available(eprosima::fastdds::dds::DataReader* reader) override;
  void on_subscription_matched(eprosima::fastdds::dds::DataReader*,
                               const eprosima::fastdds::dds::SubscriptionMatchedStatus&) override;
  void on_requested_incompatible_qos(
      eprosima::fastdds::dds::DataReader*,
      const eprosima::fastdds::dds::RequestedIncompatibleQosStatus&) override;
  void on_requested_deadline_missed(
      eprosima::fastdds::dds::DataReader*,
      const eprosima::fastdds::dds::RequestedDeadlineMissedStatus&) override;
  void on_sample_lost(eprosima::fastdds::dds::DataReader*,
                      const eprosima::fastdds::dds::SampleLostStatus&) override;

 private:
  std::shared_ptr<NodeCore> core_;
  std::string topic_;
  QosProfile qos_;
  eprosima::fastdds::dds::TypeSupport type_;
  eprosima::fastdds::dds::Topic* dds_topic_{nullptr};
  eprosima::fastdds::dds::DataReader* reader_{nullptr};
  SampleHandler handler_;
  void* sample_{nullptr};     // the take buffer, guarded by handler_mutex_
  std::mutex handler_mutex_;  // held while a handler runs, so close() waits for it
  bool closed_{false};
  MatchTracker matches_;
};

}  // namespace duo::services
