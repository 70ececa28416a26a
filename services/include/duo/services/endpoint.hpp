#pragma once
// The untyped endpoints under Publisher<T>, Subscription<T> and the services: each owns one
// DDS writer or reader, logs its QoS events and counts its matches. Their DDS entities and
// listeners live in services/src (pimpl), so this header, and every header of ours that
// includes it, is free of Fast DDS.

#include <chrono>
#include <functional>
#include <memory>
#include <string>

#include "duo/services/identity.hpp"
#include "duo/services/match_tracker.hpp"
#include "duo/services/qos.hpp"
#include "duo/services/type_support.hpp"

namespace duo::services {

class NodeCore;

class WriterEndpoint {
 public:
  WriterEndpoint(std::shared_ptr<NodeCore> core, const std::string& dds_topic,
                 const TypeSupportHandle& type, const QosProfile& qos);
  ~WriterEndpoint();
  WriterEndpoint(const WriterEndpoint&) = delete;
  WriterEndpoint& operator=(const WriterEndpoint&) = delete;

  //! Writes one sample (a message of the endpoint's type); false when DDS refused it (logged).
  bool write(const void* sample);
  //! Writes one sample whose related_sample_identity is `related` (request/reply). On success
  //! `*written`, when given, is the identity DDS gave the sample.
  bool write(const void* sample, const SampleId& related, SampleId* written = nullptr);
  const std::string& topic() const;
  Guid guid() const;
  const MatchTracker& matches() const;
  MatchTracker& matches();
  //! Blocks until every reliable reader has acknowledged what was written (or the timeout):
  //! a process that is about to leave calls it so its last samples are not lost with it.
  bool wait_for_acknowledgments(std::chrono::milliseconds timeout);

 private:
  class Impl;  // services/src/dds/writer_endpoint.cpp: the DataWriter and its listener
  std::unique_ptr<Impl> impl_;
};

//! What a reader passes on about a sample besides its data.
struct SampleMeta {
  SampleId identity;  // the sample's own
  SampleId related;   // its related_sample_identity (request/reply)
  //! The writer's timestamp of it (DDS source timestamp) [ns since the Unix epoch]; 0: none.
  std::int64_t source_time_ns{0};
};

class ReaderEndpoint {
 public:
  //! Called on a DDS thread with each valid sample (as the type's buffer) and its identities.
  using SampleHandler = std::function<void(void* sample, const SampleMeta& meta)>;

  ReaderEndpoint(std::shared_ptr<NodeCore> core, const std::string& dds_topic,
                 const TypeSupportHandle& type, const QosProfile& qos, SampleHandler handler);
  ~ReaderEndpoint();
  ReaderEndpoint(const ReaderEndpoint&) = delete;
  ReaderEndpoint& operator=(const ReaderEndpoint&) = delete;

  const std::string& topic() const;
  Guid guid() const;
  const MatchTracker& matches() const;
  MatchTracker& matches();
  //! Detaches the listener so no handler runs after this returns.
  void close();

 private:
  class Impl;  // services/src/dds/reader_endpoint.cpp: the DataReader and its listener
  std::unique_ptr<Impl> impl_;
};

}  // namespace duo::services
