// A /duo/plan writer built with an unbounded copy of DuoPlan (idl/UnboundedDuoPlan.idl, under
// DuoPlan's DDS type name), on raw Fast DDS as a foreign participant would be: it waits until
// it has matched --readers readers, publishes one plan of --points points for the left robot
// and --right-points (at most --points) for the right one, starting --start-in seconds from
// now, prints "published <id>" and stays until SIGINT/SIGTERM.
#include <cmath>
#include <fastdds/dds/core/status/PublicationMatchedStatus.hpp>
#include <fastdds/dds/domain/DomainParticipant.hpp>
#include <fastdds/dds/domain/DomainParticipantFactory.hpp>
#include <fastdds/dds/publisher/DataWriter.hpp>
#include <fastdds/dds/publisher/Publisher.hpp>
#include <fastdds/dds/publisher/qos/DataWriterQos.hpp>
#include <fastdds/dds/topic/TypeSupport.hpp>
#include <iostream>
#include <optional>

#include "UnboundedDuoPlanPubSubTypes.h"
#include "duo/common/app.hpp"

namespace {

namespace fdds = eprosima::fastdds::dds;

class UnboundedPlanType : public duo_test::msg::UnboundedDuoPlanPubSubType {
 public:
  UnboundedPlanType() { setName("duo_msgs::msg::dds_::DuoPlan_"); }
};

duo_test::msg::UnboundedDuoPlan make_plan(std::uint32_t id, int points, int right_points,
                                          double start_in) {
  duo_test::msg::UnboundedDuoPlan plan;
  plan.plan_id(id);
  plan.scenario("oversize");
  plan.left_robot("left");
  plan.right_robot("right");
  plan.step_time(0.1);
  plan.net_length(0.8);
  const double start =
      std::chrono::duration<double>(std::chrono::system_clock::now().time_since_epoch()).count() +
      start_in;
  plan.start_time().sec(static_cast<std::int32_t>(start));
  plan.start_time().nanosec(static_cast<std::uint32_t>((start - std::floor(start)) * 1e9));
  plan.left().resize(static_cast<std::size_t>(points));
  plan.right().resize(static_cast<std::size_t>(right_points));
  for (int i = 0; i < points; ++i) {
    auto& l = plan.left()[i];
    l.t(0.1 * i);
    l.x(0.5);
    l.y(1.0);
    if (i >= right_points) continue;
    auto& r = plan.right()[i];
    r = l;
    r.y(1.6);
  }
  return plan;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"publish one plan of an unbounded DuoPlan type, for tests",
               "services_unbounded_plan_writer"};
  duo::app::CommonOptions common;
  duo::app::add_common_options(app, common);
  std::uint32_t plan_id = 1;
  int points = 1000000;
  std::optional<int> right_points;
  int readers = 1;
  double start_in = 5.0;
  app.add_option("--plan-id", plan_id, "the plan's id");
  app.add_option("--points", points, "points per robot")->check(CLI::NonNegativeNumber);
  app.add_option("--right-points", right_points, "points of the right robot (default: --points)")
      ->check(CLI::NonNegativeNumber);
  app.add_option("--readers", readers, "readers to wait for before publishing");
  app.add_option("--start-in", start_in, "seconds from now to the plan's start");
  return duo::app::run(app, argc, argv, common, [&] {
    duo::app::install_signal_handlers();
    auto plan =
        make_plan(plan_id, points, std::min(right_points.value_or(points), points), start_in);
    auto* factory = fdds::DomainParticipantFactory::get_instance();
    auto* participant = factory->create_participant(duo::app::resolve_domain(common.domain),
                                                    factory->get_default_participant_qos());
    if (participant == nullptr) throw std::runtime_error("could not create the participant");
    fdds::TypeSupport type(new UnboundedPlanType());
    type.register_type(participant);
    auto* topic =
        participant->create_topic("rt/duo/plan", type.get_type_name(), fdds::TOPIC_QOS_DEFAULT);
    auto* publisher = participant->create_publisher(fdds::PUBLISHER_QOS_DEFAULT);
    fdds::DataWriterQos qos = publisher->get_default_datawriter_qos();
    qos.reliability().kind = fdds::RELIABLE_RELIABILITY_QOS;
    qos.durability().kind = fdds::TRANSIENT_LOCAL_DURABILITY_QOS;
    qos.history().kind = fdds::KEEP_LAST_HISTORY_QOS;
    qos.history().depth = 1;
    auto* writer = publisher->create_datawriter(topic, qos);
    if (writer == nullptr) throw std::runtime_error("could not create the writer");
    fdds::PublicationMatchedStatus matched;
    while (writer->get_publication_matched_status(matched) == ReturnCode_t::RETCODE_OK &&
           matched.current_count < readers) {
      if (duo::app::wait_for_shutdown(std::chrono::milliseconds(20))) return duo::app::kExitFailed;
    }
    if (!writer->write(&plan)) throw std::runtime_error("write failed");
    std::cout << "published " << plan_id << std::endl;
    while (!duo::app::wait_for_shutdown(std::chrono::milliseconds(200))) {
    }
    participant->delete_contained_entities();
    factory->delete_participant(participant);
    return duo::app::kExitOk;
  });
}
