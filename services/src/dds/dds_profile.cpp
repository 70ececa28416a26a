#include "dds_profile.hpp"

#include <fastdds/dds/domain/DomainParticipantFactory.hpp>
#include <fastdds/dds/domain/qos/DomainParticipantQos.hpp>
#include <fastdds/dds/log/Log.hpp>
#include <fastdds/dds/log/StdoutErrConsumer.hpp>
#include <mutex>
#include <stdexcept>
#include <string>
#include <utility>

#include "duo/common/dds_profile.hpp"
#include "duo/common/input.hpp"
#include "duo/common/log.hpp"

namespace duo::services {

namespace dds = eprosima::fastdds::dds;

namespace {
std::mutex g_mutex;
bool g_announced = false;
std::string g_loaded;  // the profile loaded so far ("" none)
std::once_flag g_log_to_stderr;
}  // namespace

void apply_dds_profile() {
  // Fast DDS prints its own errors (a refused security handshake, an oversize sample) on
  // stdout, in the middle of what `duo topic echo` or `duo node list` print there: stderr is
  // where a program's complaints go. Before any consumer of ours is registered.
  std::call_once(g_log_to_stderr, [] {
    dds::Log::ClearConsumers();
    dds::Log::RegisterConsumer(std::make_unique<dds::StdoutErrConsumer>());
  });
  std::lock_guard lock(g_mutex);
  auto* factory = dds::DomainParticipantFactory::get_instance();
  // Fast DDS 2.9 reads FASTRTPS_DEFAULT_PROFILES_FILE only inside create_participant, after
  // the caller has taken the default QoS: without this the first participant never saw it.
  factory->load_profiles();
  const auto profile = app::dds_profile();
  auto log = log::get("dds");
  if (!profile) {
    if (!std::exchange(g_announced, true)) log->debug("DDS profile: {}", app::describe(profile));
    return;
  }
  if (profile->path == g_loaded) return;
  const std::string what = "dds profile " + app::describe(profile);
  if (const auto problem = input::file_problem(profile->path); !problem.empty()) {
    throw std::invalid_argument(what + ": " + problem);
  }
  const dds::DomainParticipantQos before = factory->get_default_participant_qos();
  if (factory->load_XML_profiles_file(profile->path) != ReturnCode_t::RETCODE_OK) {
    dds::Log::Flush();  // Fast DDS's lines (its own thread's) first, our one line last
    throw std::invalid_argument(what +
                                ": not valid Fast DDS XML (Fast DDS's XMLPARSER lines say why)");
  }
  // load_XML_profiles_file registers the file's default participant profile but leaves the
  // factory's default QoS as it was: reset it from the profiles now loaded.
  factory->set_default_participant_qos(dds::PARTICIPANT_QOS_DEFAULT);
  g_loaded = profile->path;
  g_announced = true;
  log->info("DDS profile: {}", app::describe(profile));
  if (factory->get_default_participant_qos() == before) {
    // Or FASTRTPS_DEFAULT_PROFILES_FILE named the same settings already.
    log->warn(
        "{}: changes nothing (does it mark a participant profile is_default_profile=\"true\"?)",
        what);
  }
}

}  // namespace duo::services
