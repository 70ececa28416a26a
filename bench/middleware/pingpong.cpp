// bench-pingpong: round-trip latency of a WheelTorque-sized message between two processes,
// through our services library and through the raw Fast DDS API, in the same run.
//
//   build/bin/bench-pingpong [--rounds 10000] [--domain N]
//
// The program re-executes itself as the echo peer (--role echo-lib / echo-raw), so both
// measurements cross a real process boundary with the same QoS: reliable, keep last 1.
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <condition_variable>
#include <csignal>
#include <cstdio>
#include <fastdds/dds/domain/DomainParticipant.hpp>
#include <fastdds/dds/domain/DomainParticipantFactory.hpp>
#include <fastdds/dds/publisher/DataWriter.hpp>
#include <fastdds/dds/publisher/Publisher.hpp>
#include <fastdds/dds/publisher/qos/DataWriterQos.hpp>
#include <fastdds/dds/subscriber/DataReader.hpp>
#include <fastdds/dds/subscriber/DataReaderListener.hpp>
#include <fastdds/dds/subscriber/SampleInfo.hpp>
#include <fastdds/dds/subscriber/Subscriber.hpp>
#include <fastdds/dds/subscriber/qos/DataReaderQos.hpp>
#include <iostream>
#include <mutex>
#include <string>
#include <thread>
#include <vector>

#include "duo/common/app.hpp"
#include "duo/services/node.hpp"
#include "duo_msgs/msg/WheelTorquePubSubTypes.h"

namespace {

namespace dds = eprosima::fastdds::dds;
using Msg = duo_msgs::msg::WheelTorque;
using Clock = std::chrono::steady_clock;

// One-slot mailbox the measuring thread waits on.
struct Mailbox {
  std::mutex m;
  std::condition_variable cv;
  std::uint32_t last{UINT32_MAX};
  void put(std::uint32_t seq) {
    {
      std::lock_guard l(m);
      last = seq;
    }
    cv.notify_one();
  }
  bool wait(std::uint32_t seq, std::chrono::milliseconds timeout) {
    std::unique_lock l(m);
    return cv.wait_for(l, timeout, [&] { return last == seq; });
  }
};

// --- through our library ---------------------------------------------------------------------

int echo_lib(int domain) {
  duo::services::Node node("pong", "/bench", domain);
  auto pub = node.create_publisher<Msg>("pong", duo::services::QosProfile::reliable());
  auto sub = node.create_subscription<Msg>("ping", duo::services::QosProfile::reliable(),
                                           [&](const Msg& m) { pub->publish(m); });
  while (!duo::app::wait_for_shutdown(std::chrono::milliseconds(100))) {
  }
  return 0;
}

// Measures blocks of round trips through our library.
class LibPinger {
 public:
  explicit LibPinger(int domain)
      : node_("ping", "/bench", domain),
        pub_(node_.create_publisher<Msg>("ping", duo::services::QosProfile::reliable())),
        sub_(node_.create_subscription<Msg>("pong", duo::services::QosProfile::reliable(),
                                            [this](const Msg& m) { box_.put(m.seq()); })) {
    pub_->wait_for_subscribers(1, std::chrono::seconds(20));
    sub_->wait_for_publishers(1, std::chrono::seconds(20));
  }
  void block(int n, std::vector<double>* rtt) {
    for (int i = 0; i < n; ++i) {
      msg_.seq(seq_++);
      const auto t0 = Clock::now();
      pub_->publish(msg_);
      if (!box_.wait(msg_.seq(), std::chrono::seconds(2))) continue;  // lost: not counted
      if (rtt) rtt->push_back(std::chrono::duration<double, std::micro>(Clock::now() - t0).count());
    }
  }

 private:
  Mailbox box_;
  duo::services::Node node_;
  std::shared_ptr<duo::services::Publisher<Msg>> pub_;
  std::shared_ptr<duo::services::Subscription<Msg>> sub_;
  Msg msg_;
  std::uint32_t seq_{0};
};

// --- through raw Fast DDS --------------------------------------------------------------------

struct RawEndpoints : dds::DataReaderListener {
  dds::DomainParticipant* participant{nullptr};
  dds::DataWriter* writer{nullptr};
  dds::DataReader* reader{nullptr};
  std::function<void(const Msg&)> on_msg;
  std::atomic<int> matched{0};

  RawEndpoints(int domain, const std::string& out, const std::string& in) {
    participant = dds::DomainParticipantFactory::get_instance()->create_participant(
        domain, dds::PARTICIPANT_QOS_DEFAULT);
    dds::TypeSupport type(new duo_msgs::msg::WheelTorquePubSubType());
    type.register_type(participant);
    auto* t_out = participant->create_topic(out, type.get_type_name(), dds::TOPIC_QOS_DEFAULT);
    auto* t_in = participant->create_topic(in, type.get_type_name(), dds::TOPIC_QOS_DEFAULT);
    dds::DataWriterQos wq = dds::DATAWRITER_QOS_DEFAULT;
    wq.reliability().kind = dds::RELIABLE_RELIABILITY_QOS;
    wq.history().kind = dds::KEEP_LAST_HISTORY_QOS;
    wq.history().depth = 1;
    dds::DataReaderQos rq = dds::DATAREADER_QOS_DEFAULT;
    rq.reliability().kind = dds::RELIABLE_RELIABILITY_QOS;
    rq.history().kind = dds::KEEP_LAST_HISTORY_QOS;
    rq.history().depth = 1;
    writer =
        participant->create_publisher(dds::PUBLISHER_QOS_DEFAULT)->create_datawriter(t_out, wq);
    reader = participant->create_subscriber(dds::SUBSCRIBER_QOS_DEFAULT)
                 ->create_datareader(t_in, rq, this);
  }
  ~RawEndpoints() override {
    reader->set_listener(nullptr);
    participant->delete_contained_entities();
    dds::DomainParticipantFactory::get_instance()->delete_participant(participant);
  }
  void on_data_available(dds::DataReader* r) override {
    Msg m;
    dds::SampleInfo info;
    while (r->take_next_sample(&m, &info) == ReturnCode_t::RETCODE_OK) {
      if (info.valid_data && on_msg) on_msg(m);
    }
  }
  void on_subscription_matched(dds::DataReader*, const dds::SubscriptionMatchedStatus& s) override {
    matched = s.current_count;
  }
};

int echo_raw(int domain) {
  RawEndpoints e(domain, "raw_pong", "raw_ping");
  e.on_msg = [&](const Msg& m) { e.writer->write(const_cast<Msg*>(&m)); };
  while (!duo::app::wait_for_shutdown(std::chrono::milliseconds(100))) {
  }
  return 0;
}

// Measures blocks of round trips through the raw API.
class RawPinger {
 public:
  explicit RawPinger(int domain) : e_(domain, "raw_ping", "raw_pong") {
    e_.on_msg = [this](const Msg& m) { box_.put(m.seq()); };
    dds::PublicationMatchedStatus st;
    for (int k = 0; k < 2000; ++k) {  // bench set-up only: poll the match for up to 20 s
      e_.writer->get_publication_matched_status(st);
      if (st.current_count > 0 && e_.matched > 0) break;
      std::this_thread::sleep_for(std::chrono::milliseconds(10));
    }
  }
  void block(int n, std::vector<double>* rtt) {
    for (int i = 0; i < n; ++i) {
      msg_.seq(seq_++);
      const auto t0 = Clock::now();
      e_.writer->write(&msg_);
      if (!box_.wait(msg_.seq(), std::chrono::seconds(2))) continue;
      if (rtt) rtt->push_back(std::chrono::duration<double, std::micro>(Clock::now() - t0).count());
    }
  }

 private:
  Mailbox box_;
  RawEndpoints e_;
  Msg msg_;
  std::uint32_t seq_{0};
};

// --- report ----------------------------------------------------------------------------------

struct Summary {
  double p50, p99, max;
  std::size_t n;
};

Summary summarise(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  if (v.empty()) return {0, 0, 0, 0};
  auto q = [&](double p) {
    return v[std::min(v.size() - 1, static_cast<std::size_t>(p * (v.size() - 1)))];
  };
  return {q(0.5), q(0.99), v.back(), v.size()};
}

pid_t spawn_self(const char* self, const std::string& role, int domain) {
  const pid_t pid = ::fork();
  if (pid == 0) {
    const std::string d = std::to_string(domain);
    ::execl(self, self, "--role", role.c_str(), "--domain", d.c_str(), "--log-level", "warn",
            static_cast<char*>(nullptr));
    ::_exit(127);
  }
  return pid;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"Ping-pong latency: services library vs raw Fast DDS", "bench-pingpong"};
  duo::app::CommonOptions common;
  duo::app::add_common_options(app, common);
  int rounds = 10000;
  std::string role = "measure";
  app.add_option("--rounds", rounds, "round trips per API")->check(CLI::PositiveNumber);
  app.add_option("--role", role, "measure | echo-lib | echo-raw (internal)")
      ->check(CLI::IsMember({"measure", "echo-lib", "echo-raw"}));
  return duo::app::run(app, argc, argv, common, [&] {
    duo::app::install_signal_handlers();
    const int domain = duo::app::resolve_domain(common.domain);
    if (role == "echo-lib") return echo_lib(domain);
    if (role == "echo-raw") return echo_raw(domain);

    // Both peers run throughout and the two APIs alternate in blocks of 250 round trips, so
    // whatever else the machine does weighs on both measurements alike.
    const pid_t lib_peer = spawn_self(argv[0], "echo-lib", domain);
    const pid_t raw_peer = spawn_self(argv[0], "echo-raw", domain);
    std::vector<double> lib_rtt, raw_rtt;
    {
      LibPinger lib_ping(domain);
      RawPinger raw_ping(domain);
      lib_ping.block(200, nullptr);  // warm-up
      raw_ping.block(200, nullptr);
      constexpr int kBlock = 250;
      for (int done = 0; done < rounds; done += kBlock) {
        const int n = std::min(kBlock, rounds - done);
        lib_ping.block(n, &lib_rtt);
        raw_ping.block(n, &raw_rtt);
      }
    }
    for (pid_t p : {lib_peer, raw_peer}) {
      ::kill(p, SIGTERM);
      ::waitpid(p, nullptr, 0);
    }
    const auto lib = summarise(lib_rtt);
    const auto raw = summarise(raw_rtt);

    std::printf(
        "WheelTorque ping-pong, %d round trips per API, reliable keep-last-1, 3 processes, "
        "interleaved\n",
        rounds);
    std::printf("%-22s %8s %10s %10s %10s\n", "api", "samples", "p50 [us]", "p99 [us]", "max [us]");
    std::printf("%-22s %8zu %10.1f %10.1f %10.1f\n", "duo::services", lib.n, lib.p50, lib.p99,
                lib.max);
    std::printf("%-22s %8zu %10.1f %10.1f %10.1f\n", "raw Fast DDS", raw.n, raw.p50, raw.p99,
                raw.max);
    std::printf("%-22s %8s %10.2f %10.2f %10.2f\n", "ratio (ours / raw)", "", lib.p50 / raw.p50,
                lib.p99 / raw.p99, lib.max / raw.max);
    return (lib.n == static_cast<std::size_t>(rounds) && raw.n == static_cast<std::size_t>(rounds))
               ? 0
               : 1;
  });
}
