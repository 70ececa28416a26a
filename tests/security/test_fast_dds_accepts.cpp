// Fast DDS 2.9.1 itself on the files duo_security writes, with participant_properties: what the
// pre-flight accepts starts, what it refuses Fast DDS refuses too (it only says less), and
// granted identities talk. The CRL goes in as dds.sec.auth.builtin.PKI-DH.identity_crl, which
// 2.9.1's PKIDH honours (PKIDH.cpp:1032-1074, verify_certificate's X509_V_FLAG_CRL_CHECK).
#include <gtest/gtest.h>

#include <cstring>
#include <fastdds/dds/domain/DomainParticipant.hpp>
#include <fastdds/dds/domain/DomainParticipantFactory.hpp>
#include <fastdds/dds/log/Log.hpp>
#include <fastdds/dds/publisher/DataWriter.hpp>
#include <fastdds/dds/publisher/Publisher.hpp>
#include <fastdds/dds/subscriber/DataReader.hpp>
#include <fastdds/dds/subscriber/SampleInfo.hpp>
#include <fastdds/dds/subscriber/Subscriber.hpp>
#include <fastdds/dds/topic/TopicDataType.hpp>
#include <fastdds/dds/topic/TypeSupport.hpp>
#include <filesystem>

#include "duo/security/identity_check.hpp"
#include "duo/security/keystore.hpp"
#include "duo/security/properties.hpp"
#include "duo/security/roles.hpp"
#include "duo/test/domain.hpp"
#include "duo/test/wait.hpp"
#include "scratch.hpp"

namespace {

namespace fs = std::filesystem;
namespace sec = duo::security;
namespace dds = eprosima::fastdds::dds;
using duo::test::Scratch;

//! A 4-byte payload: a type of our own, so that the test needs no generated code.
struct Word {
  std::uint32_t value{0};
};
class WordType : public dds::TopicDataType {
 public:
  WordType() {
    setName("duo_test::Word");
    m_typeSize = 8;
    m_isGetKeyDefined = false;
  }
  bool serialize(void* data, eprosima::fastrtps::rtps::SerializedPayload_t* p) override {
    const unsigned char header[4] = {0, 1, 0, 0};  // CDR, little endian
    std::memcpy(p->data, header, 4);
    std::memcpy(p->data + 4, &static_cast<Word*>(data)->value, 4);
    p->length = 8;
    return true;
  }
  bool deserialize(eprosima::fastrtps::rtps::SerializedPayload_t* p, void* data) override {
    if (p->length < 8) return false;
    std::memcpy(&static_cast<Word*>(data)->value, p->data + 4, 4);
    return true;
  }
  std::function<std::uint32_t()> getSerializedSizeProvider(void*) override {
    return [] { return 8u; };
  }
  void* createData() override { return new Word; }
  void deleteData(void* data) override { delete static_cast<Word*>(data); }
  bool getKey(void*, eprosima::fastrtps::rtps::InstanceHandle_t*, bool) override { return false; }
};

//! A secured participant on `domain` with the identity in `f`; nullptr when Fast DDS refuses.
class Participant {
 public:
  Participant(const sec::EnclaveFiles& f, int domain) {
    auto* factory = dds::DomainParticipantFactory::get_instance();
    auto qos = factory->get_default_participant_qos();
    for (const auto& [name, value] : sec::participant_properties(f)) {
      qos.properties().properties().emplace_back(name, value);
    }
    p_ = factory->create_participant(domain, qos);
    if (p_ != nullptr) type_.register_type(p_);
  }
  ~Participant() {
    if (p_ == nullptr) return;
    p_->delete_contained_entities();
    dds::DomainParticipantFactory::get_instance()->delete_participant(p_);
  }
  Participant(const Participant&) = delete;
  Participant& operator=(const Participant&) = delete;

  bool started() const { return p_ != nullptr; }
  dds::DataWriter* writer(const std::string& topic) {
    auto* pub = p_->create_publisher(dds::PUBLISHER_QOS_DEFAULT);
    dds::DataWriterQos qos = dds::DATAWRITER_QOS_DEFAULT;
    qos.reliability().kind = dds::RELIABLE_RELIABILITY_QOS;
    qos.durability().kind = dds::TRANSIENT_LOCAL_DURABILITY_QOS;
    return pub->create_datawriter(this->topic(topic), qos);
  }
  dds::DataReader* reader(const std::string& topic) {
    auto* sub = p_->create_subscriber(dds::SUBSCRIBER_QOS_DEFAULT);
    dds::DataReaderQos qos = dds::DATAREADER_QOS_DEFAULT;
    qos.reliability().kind = dds::RELIABLE_RELIABILITY_QOS;
    qos.durability().kind = dds::TRANSIENT_LOCAL_DURABILITY_QOS;
    return sub->create_datareader(this->topic(topic), qos);
  }

 private:
  dds::Topic* topic(const std::string& name) {
    if (auto* known = dynamic_cast<dds::Topic*>(p_->lookup_topicdescription(name))) return known;
    return p_->create_topic(name, type_.get_type_name(), dds::TOPIC_QOS_DEFAULT);
  }
  dds::DomainParticipant* p_{nullptr};
  dds::TypeSupport type_{new WordType};
};

class FastDdsSecurity : public testing::Test {
 protected:
  static void SetUpTestSuite() {
    scratch_ = new Scratch;
    sec::create_keystore(ks());
  }
  static void TearDownTestSuite() {
    dds::Log::Flush();
    delete scratch_;
  }
  static fs::path ks() { return scratch_->path() / "ks"; }
  static sec::EnclaveFiles files(const std::string& id) { return sec::enclave_files(ks(), id); }
  //! Whether check_identity refuses `f`; Fast DDS must agree.
  static bool refused_by_check(const sec::EnclaveFiles& f, const std::string& id) {
    try {
      sec::check_identity(f, id);
      return false;
    } catch (const std::invalid_argument&) {
      return true;
    }
  }

  static inline Scratch* scratch_{nullptr};
  duo::test::DomainLease domain_;
  Scratch mine_;
};

TEST_F(FastDdsSecurity, StartsEveryIdentityAndGrantsOnlyItsOwnTopics) {
  for (const auto& id : sec::standard_identities()) {
    Participant p(files(id), domain_.id());
    EXPECT_TRUE(p.started()) << id;
  }
  Participant monitor(files("monitor"), domain_.id());
  ASSERT_TRUE(monitor.started());
  EXPECT_EQ(monitor.writer("rt/duo/left/wheel_torque"), nullptr);  // "not found in allow rule"
  EXPECT_NE(monitor.reader("rt/duo/left/wheel_torque"), nullptr);
  EXPECT_NE(monitor.writer("rt/duo/stop"), nullptr);
  Participant controller(files("controller-left"), domain_.id());
  ASSERT_TRUE(controller.started());
  EXPECT_NE(controller.writer("rt/duo/left/wheel_torque"), nullptr);
  EXPECT_EQ(controller.writer("rt/duo/right/wheel_torque"), nullptr);
  // permission_problem says the same as Fast DDS.
  EXPECT_NE(sec::permission_problem(files("monitor"), "monitor", "rt/duo/left/wheel_torque", true),
            "");
  EXPECT_EQ(sec::permission_problem(files("controller-left"), "controller-left",
                                    "rt/duo/left/wheel_torque", true),
            "");
}

TEST_F(FastDdsSecurity, RefusesWhatThePreflightRefuses) {
  // expired
  const auto expired = mine_ / "expired";
  fs::copy(ks(), expired, fs::copy_options::recursive);
  sec::create_identity(expired, "bridge-right", {"", *sec::parse_utc_time("2020-01-01"), true});
  // revoked: the old identity kept, the new CRL given to it
  const auto revoked = mine_ / "revoked";
  fs::copy(ks() / "enclaves/planner", revoked);
  const auto rotated = mine_ / "rotated";
  fs::copy(ks(), rotated, fs::copy_options::recursive);
  sec::create_identity(rotated, "planner", {"", {}, true});
  fs::copy_file(rotated / "public/identity_ca.crl.pem", revoked / "identity_ca.crl.pem",
                fs::copy_options::overwrite_existing);
  // another keystore's identity with our CAs
  const auto other = mine_ / "other";
  sec::create_keystore(other);
  const auto stranger = mine_ / "stranger";
  fs::copy(ks() / "enclaves/monitor", stranger);
  fs::copy_file(other / "enclaves/monitor/cert.pem", stranger / "cert.pem",
                fs::copy_options::overwrite_existing);
  fs::copy_file(other / "enclaves/monitor/key.pem", stranger / "key.pem",
                fs::copy_options::overwrite_existing);

  const std::vector<std::pair<sec::EnclaveFiles, std::string>> cases{
      {sec::enclave_files(expired, "bridge-right"), "bridge-right"},
      {sec::enclave_files_in(revoked), "planner"},
      {sec::enclave_files_in(stranger), "monitor"},
  };
  for (const auto& [f, id] : cases) {
    EXPECT_TRUE(refused_by_check(f, id)) << f.dir;
    Participant p(f, domain_.id());
    EXPECT_FALSE(p.started()) << f.dir;
  }
  // The new planner of the rotated keystore starts, with the CRL revoking the old one.
  Participant fresh(sec::enclave_files(rotated, "planner"), domain_.id());
  EXPECT_TRUE(fresh.started());
}

TEST_F(FastDdsSecurity, GrantedIdentitiesExchangeEncryptedSamples) {
  Participant controller(files("controller-left"), domain_.id());
  Participant bridge(files("bridge-left"), domain_.id());
  ASSERT_TRUE(controller.started() && bridge.started());
  auto* writer = controller.writer("rt/duo/left/wheel_torque");
  auto* reader = bridge.reader("rt/duo/left/wheel_torque");
  ASSERT_NE(writer, nullptr);
  ASSERT_NE(reader, nullptr);
  Word w{42};
  ASSERT_TRUE(writer->write(&w));  // 2.9.1: bool
  Word got;
  const bool received = duo::test::wait_until(
      [&] {
        dds::SampleInfo info;
        return reader->take_next_sample(&got, &info) ==
                   eprosima::fastrtps::types::ReturnCode_t::RETCODE_OK &&
               info.valid_data;
      },
      std::chrono::seconds(20), std::chrono::milliseconds(20));
  ASSERT_TRUE(received) << "the authenticated handshake and the sample took over 20 s";
  EXPECT_EQ(got.value, 42u);
}

}  // namespace
