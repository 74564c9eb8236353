// Malformed samples from the DDS domain: each is refused by the type support the readers use
// (dds::DeserializeSample, dds::CheckedType), and a reader drops it and goes on with the next.
// The inputs are those the fuzz targets fuzz/dds_request_fuzz and fuzz/dds_result_fuzz found,
// reduced to the bytes that matter.
#include "evogait/dds/sample.h"

#include <gtest/gtest.h>

#include <chrono>
#include <condition_variable>
#include <cstdlib>
#include <cstring>
#include <mutex>
#include <string>
#include <thread>
#include <vector>

#include <fastrtps/xmlparser/XMLProfileManager.h>

#include "../test_domain.h"
#include "evogait/dds/participant.h"
#include "evogaitPubSubTypes.h"

namespace ed = evogait::dds;
namespace msg = evogait::msg;
using eprosima::fastrtps::rtps::SerializedPayload_t;

namespace {

std::vector<unsigned char> Serialized(const msg::EvaluationRequest& r);

// A well-formed request of protocol 3, recorded, as bytes (CDR, little endian, with its
// encapsulation header); kRecordOffset is where its `record` byte lies: after the two empty ids
// (8 bytes each with padding), the protocol version and padding (8), the three ids (16) and the
// fourteen genes (112). Fast CDR throws BadParamException for a boolean other than 0 or 1, which the
// generated type support does not catch.
constexpr std::size_t kRecordOffset = 4 + 152;
std::vector<unsigned char> GoodRequest() {
  msg::EvaluationRequest r;
  r.protocol_version(3);
  r.record(true);
  return Serialized(r);
}
const std::vector<unsigned char> kRequestWithBadBool = [] {
  std::vector<unsigned char> b = GoodRequest();
  b.at(kRecordOffset) = 2;
  return b;
}();

// An EvaluationResult whose `ok` byte is 2.
const std::vector<unsigned char> kResultWithBadBool = {
    0x00, 0x01, 0x00, 0x00,                          // encapsulation: CDR_LE
    0x01, 0x00, 0x00, 0x00, 0x00, 0x00, 0x00, 0x00,  // request_id "", padding
    0x01, 0x00, 0x00, 0x00, 0x00,                    // worker_id ""
    0x02};                                           // ok: 2

std::vector<unsigned char> Serialized(const msg::EvaluationRequest& r) {
  msg::EvaluationRequestPubSubType type;
  auto* data = const_cast<msg::EvaluationRequest*>(&r);
  SerializedPayload_t payload(type.getSerializedSizeProvider(data)());
  EXPECT_TRUE(type.serialize(data, &payload));
  return {payload.data, payload.data + payload.length};
}

// Writes any bytes as a sample of the EvaluationRequest type: a peer whose serialiser is broken.
class RawRequestType : public eprosima::fastdds::dds::TopicDataType {
 public:
  RawRequestType() {
    setName(msg::EvaluationRequestPubSubType().getName());
    m_typeSize = 4096;
    m_isGetKeyDefined = true;  // the type is keyed (request_id)
  }
  bool serialize(void* data, SerializedPayload_t* payload) override {
    const auto& bytes = *static_cast<std::vector<unsigned char>*>(data);
    std::memcpy(payload->data, bytes.data(), bytes.size());
    payload->length = static_cast<std::uint32_t>(bytes.size());
    return true;
  }
  bool deserialize(SerializedPayload_t*, void*) override { return false; }
  std::function<std::uint32_t()> getSerializedSizeProvider(void* data) override {
    const auto n =
        static_cast<std::uint32_t>(static_cast<std::vector<unsigned char>*>(data)->size());
    return [n] { return n; };
  }
  void* createData() override { return new std::vector<unsigned char>(); }
  void deleteData(void* data) override { delete static_cast<std::vector<unsigned char>*>(data); }
  bool getKey(void* data, eprosima::fastrtps::rtps::InstanceHandle_t* handle, bool) override {
    const auto& bytes = *static_cast<std::vector<unsigned char>*>(data);
    for (std::size_t i = 0; i < 16; ++i)
      handle->value[i] = i < bytes.size() ? bytes[bytes.size() - 1 - i] : 0;
    return true;
  }
};

}  // namespace

// fuzz/dds_request_fuzz: a request with a boolean byte of 2 threw out of the type support.
TEST(Sample, ARequestWithABadBooleanIsRefused) {
  msg::EvaluationRequest r;
  EXPECT_FALSE(ed::DeserializeSample<msg::EvaluationRequestPubSubType>(
      kRequestWithBadBool.data(), kRequestWithBadBool.size(), r));
  // The same bytes with record = 1 are a request.
  const std::vector<unsigned char> good = GoodRequest();
  ASSERT_EQ(good.at(kRecordOffset), 1);
  ASSERT_TRUE(ed::DeserializeSample<msg::EvaluationRequestPubSubType>(good.data(), good.size(), r));
  EXPECT_EQ(r.protocol_version(), 3u);
  EXPECT_TRUE(r.record());
}

// fuzz/dds_result_fuzz: a result with a boolean byte of 2 threw out of the type support.
TEST(Sample, AResultWithABadBooleanIsRefused) {
  msg::EvaluationResult r;
  EXPECT_FALSE(ed::DeserializeSample<msg::EvaluationResultPubSubType>(
      kResultWithBadBool.data(), kResultWithBadBool.size(), r));
}

// A reader on the domain drops a malformed sample between two good ones, instead of the
// exception ending the process ("terminate called after throwing an instance of
// BadParamException": a worker killed by one bad sample from any peer).
TEST(Sample, AReaderDropsAMalformedSampleAndGoesOn) {
  setenv("FASTRTPS_DEFAULT_PROFILES_FILE",
         (std::string(EVOGAIT_SOURCE_DIR_FOR_TESTS) + "/config/dds/loopback.xml").c_str(), 1);
  const int domain = TestDomain();
  std::mutex mutex;
  std::condition_variable cv;
  std::vector<std::string> got;
  ed::Participant pr("sample-test-reader", domain);
  // Through the transport, as from another process: the reader takes the sample on Fast DDS's
  // receiving thread, where an exception would end the process.
  using eprosima::fastrtps::xmlparser::XMLProfileManager;
  struct Restore {  // the process's settings as they were, however the test ends
    eprosima::fastrtps::LibrarySettingsAttributes before = XMLProfileManager::library_settings();
    ~Restore() { XMLProfileManager::library_settings(before); }
  } restore;
  eprosima::fastrtps::LibrarySettingsAttributes no_intraprocess = restore.before;
  no_intraprocess.intraprocess_delivery = eprosima::fastrtps::INTRAPROCESS_OFF;
  XMLProfileManager::library_settings(no_intraprocess);
  ed::Reader<msg::EvaluationRequest, msg::EvaluationRequestPubSubType> reader(
      pr, ed::topics::kEvaluationRequest, ed::QosClass::kReliable,
      [&](const msg::EvaluationRequest& r, const auto&) {
        std::lock_guard<std::mutex> lock(mutex);
        got.push_back(r.request_id());
        cv.notify_all();
      });

  ed::Participant pw("sample-test-raw-writer", domain);
  eprosima::fastdds::dds::TypeSupport raw(new RawRequestType());
  ASSERT_EQ(raw.register_type(pw.get()), eprosima::fastrtps::types::ReturnCode_t::RETCODE_OK);
  auto* topic = pw.get()->create_topic(ed::topics::kEvaluationRequest, raw.get_type_name(),
                                       eprosima::fastdds::dds::TOPIC_QOS_DEFAULT);
  ASSERT_NE(topic, nullptr);
  auto* writer = pw.CreateWriter(topic, ed::QosClass::kReliable);
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(20);
  auto writer_matched = [&] {
    eprosima::fastdds::dds::PublicationMatchedStatus status;
    writer->get_publication_matched_status(status);
    return status.current_count;
  };
  // Both sides: a volatile writer sends nothing to a reader it has not matched yet.
  while ((reader.MatchedWriters() < 1 || writer_matched() < 1) &&
         std::chrono::steady_clock::now() < deadline)
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  ASSERT_EQ(reader.MatchedWriters(), 1);
  ASSERT_EQ(writer_matched(), 1);

  msg::EvaluationRequest valid;
  valid.request_id("first");
  valid.worker_id("w");
  auto bad = kRequestWithBadBool;
  auto good = Serialized(valid);
  msg::EvaluationRequest second = valid;
  second.request_id("second");
  auto good2 = Serialized(second);
  ASSERT_TRUE(writer->write(&good));
  ASSERT_TRUE(writer->write(&bad));
  ASSERT_TRUE(writer->write(&good2));
  std::unique_lock<std::mutex> lock(mutex);
  cv.wait_until(lock, deadline, [&] { return got.size() >= 2; });
  lock.unlock();
  std::this_thread::sleep_for(std::chrono::milliseconds(300));  // anything more would arrive by now
  lock.lock();
  EXPECT_EQ(got, (std::vector<std::string>{"first", "second"}));
}
