#pragma once
// A Node is one process's presence on the DDS domain: one DomainParticipant, named so that
// other participants (and `duo node list`) see who it is, and the factory of its endpoints.

#include <memory>
#include <mutex>
#include <string>

#include "duo/msgs/all.hpp"
#include "duo/services/graph.hpp"
#include "duo/services/publisher.hpp"
#include "duo/services/qos.hpp"
#include "duo/services/raw_publisher.hpp"
#include "duo/services/raw_subscription.hpp"
#include "duo/services/service.hpp"
#include "duo/services/subscription.hpp"
#include "duo/services/type_support.hpp"

namespace duo::services {

class NodeCore;

struct NodeOptions {
  std::string name;     // e.g. "bridge"
  std::string ns{"/"};  // e.g. "/duo/left"; relative topic names resolve against it
  int domain_id{0};
  //! How long peers wait before declaring this node gone when it dies without saying so.
  std::chrono::milliseconds lease_duration{std::chrono::milliseconds(3000)};
};

class Node {
 public:
  //! Creates the participant. Throws std::runtime_error naming the step that failed.
  explicit Node(const NodeOptions& options);
  Node(const std::string& name, const std::string& ns, int domain_id);
  ~Node();
  Node(const Node&) = delete;
  Node& operator=(const Node&) = delete;

  const std::string& name() const;
  const std::string& ns() const;
  std::string fully_qualified_name() const;  // "/duo/left/bridge"
  int domain_id() const;

  //! "odom" -> "<ns>/odom"; "/duo/stop" stays; "~/status" -> "<fqn>/status".
  //! Throws std::invalid_argument on an invalid ROS name.
  std::string resolve(const std::string& name) const;

  template <typename T>
  std::shared_ptr<Publisher<T>> create_publisher(const std::string& topic, const QosProfile& qos) {
    const std::string ros = resolve(topic);
    return std::make_shared<Publisher<T>>(
        ros, make_writer(topic_to_dds(ros), type_support_for<T>(), qos));
  }

  //! `callback` runs on a DDS thread, once per sample; keep it short and thread-safe.
  template <typename T>
  std::shared_ptr<Subscription<T>> create_subscription(
      const std::string& topic, const QosProfile& qos,
      typename Subscription<T>::Callback callback = {}) {
    const std::string ros = resolve(topic);
    auto sub = std::shared_ptr<Subscription<T>>(new Subscription<T>(ros, std::move(callback)));
    sub->attach(make_reader(topic_to_dds(ros), type_support_for<T>(), qos, sub->sample_handler()));
    return sub;
  }

  //! A raw subscription (raw_subscription.hpp) on `topic`, whose type is `dds_type` (a DDS
  //! type name, as GraphEndpoint::type). Its readers live on a second participant of this node,
  //! "<name>_raw", created with the first of them: one participant cannot hold a raw and a
  //! typed type support under the same type name, and this node may have typed endpoints of
  //! that type. Throws std::runtime_error when DDS refuses the reader.
  std::shared_ptr<RawSubscription> create_raw_subscription(const std::string& topic,
                                                           const std::string& dds_type,
                                                           const QosProfile& qos,
                                                           RawSubscription::Callback callback);
  //! A raw publisher (raw_publisher.hpp) on `topic` of type `dds_type` (a DDS type name), on
  //! the same second participant as the raw readers. Throws std::runtime_error when DDS refuses
  //! the writer.
  std::shared_ptr<RawPublisher> create_raw_publisher(const std::string& topic,
                                                     const std::string& dds_type,
                                                     const QosProfile& qos);

  template <typename Req, typename Rep>
  std::shared_ptr<ServiceServer<Req, Rep>> create_service(
      const std::string& service, typename ServiceServer<Req, Rep>::Handler handler) {
    const std::string ros = resolve(service);
    auto server = std::shared_ptr<ServiceServer<Req, Rep>>(
        new ServiceServer<Req, Rep>(ros, std::move(handler)));
    server->attach(make_writer(service_reply_topic(ros), type_support_for<Rep>(), service_qos()),
                   make_reader(service_request_topic(ros), type_support_for<Req>(), service_qos(),
                               server->sample_handler()));
    return server;
  }

  template <typename Req, typename Rep>
  std::shared_ptr<ServiceClient<Req, Rep>> create_client(const std::string& service) {
    const std::string ros = resolve(service);
    auto client = std::shared_ptr<ServiceClient<Req, Rep>>(new ServiceClient<Req, Rep>(ros));
    client->attach(make_writer(service_request_topic(ros), type_support_for<Req>(), service_qos()),
                   make_reader(service_reply_topic(ros), type_support_for<Rep>(), service_qos(),
                               client->sample_handler()));
    return client;
  }

  //! Everything this node has discovered on the domain so far (itself included).
  GraphSnapshot graph() const;

  //! The QoS of both halves of a service: reliable, volatile, keep all.
  static QosProfile service_qos();

 private:
  std::shared_ptr<WriterEndpoint> make_writer(const std::string& dds_topic,
                                              const TypeSupportHandle& type, const QosProfile& qos);
  std::shared_ptr<ReaderEndpoint> make_reader(const std::string& dds_topic,
                                              const TypeSupportHandle& type, const QosProfile& qos,
                                              ReaderEndpoint::SampleHandler handler);

  //! The raw endpoints' participant, made on first use.
  std::shared_ptr<NodeCore> raw_core();

  std::shared_ptr<NodeCore> core_;
  std::mutex raw_mutex_;
  std::shared_ptr<NodeCore> raw_core_;  // the raw readers' participant, made on first use
};

}  // namespace duo::services
