#include "groundcell/fastdds_bus.hpp"

#include <fastdds/dds/domain/DomainParticipant.hpp>
#include <fastdds/dds/domain/DomainParticipantFactory.hpp>
#include <fastdds/dds/publisher/DataWriter.hpp>
#include <fastdds/dds/publisher/Publisher.hpp>
#include <fastdds/dds/subscriber/DataReader.hpp>
#include <fastdds/dds/subscriber/DataReaderListener.hpp>
#include <fastdds/dds/subscriber/SampleInfo.hpp>
#include <fastdds/dds/subscriber/Subscriber.hpp>
#include <fastdds/dds/topic/Topic.hpp>
#include <fastdds/dds/topic/TypeSupport.hpp>

#include <cstdlib>
#include <set>

#include "groundcell/qos.hpp"

namespace groundcell {

namespace dds = eprosima::fastdds::dds;

namespace {

uint64_t HandleHash(const eprosima::fastrtps::rtps::InstanceHandle_t& h) {
  uint64_t v = 1469598103934665603ULL;
  for (int i = 0; i < 16; ++i) v = (v ^ h.value[i]) * 1099511628211ULL;
  return v;
}

void LoadProfilesOnce(const std::string& file) {
  static std::mutex mu;
  static std::set<std::string> loaded;
  std::lock_guard<std::mutex> lock(mu);
  if (loaded.count(file) != 0) return;
  if (dds::DomainParticipantFactory::get_instance()->load_XML_profiles_file(file) != ReturnCode_t::RETCODE_OK) {
    throw Error(file + ": Fast DDS could not load the QoS profiles (see its log above)");
  }
  loaded.insert(file);
}

class FastWriter : public RawWriter {
 public:
  FastWriter(dds::Publisher* pub, dds::DataWriter* w) : pub_(pub), w_(w) {}
  ~FastWriter() override { pub_->delete_datawriter(w_); }
  bool Write(const void* sample) override { return w_->write(const_cast<void*>(sample)); }
  bool WaitForAcks(std::chrono::milliseconds timeout) override {
    const auto ns = std::chrono::nanoseconds(timeout).count();
    return w_->wait_for_acknowledgments(eprosima::fastrtps::Duration_t(static_cast<int32_t>(ns / 1000000000),
                                                                        static_cast<uint32_t>(ns % 1000000000))) ==
           ReturnCode_t::RETCODE_OK;
  }
  int MatchedReaders() const override {
    dds::PublicationMatchedStatus st;
    w_->get_publication_matched_status(st);
    return st.current_count;
  }

 private:
  dds::Publisher* pub_;
  dds::DataWriter* w_;
};

class FastReader : public RawReader, public dds::DataReaderListener {
 public:
  FastReader(const idl::RecordTypeInfo& type, RawHandlers h) : type_(type), h_(std::move(h)) {
    buffer_ = type_.create();
  }
  ~FastReader() override {
    if (reader_ != nullptr) {
      reader_->set_listener(nullptr);
      sub_->delete_datareader(reader_);
    }
    type_.destroy(buffer_);
  }
  void Attach(dds::Subscriber* sub, dds::DataReader* r) {
    sub_ = sub;
    reader_ = r;
  }
  int MatchedWriters() const override {
    dds::SubscriptionMatchedStatus st;
    reader_->get_subscription_matched_status(st);
    return st.current_count;
  }
  void on_data_available(dds::DataReader* reader) override {
    std::lock_guard<std::mutex> lock(mu_);
    dds::SampleInfo info;
    while (reader->take_next_sample(buffer_, &info) == ReturnCode_t::RETCODE_OK) {
      if (!info.valid_data || !h_.on_data) continue;
      SampleInfo si;
      si.source_wall_ns = info.source_timestamp.to_ns();
      si.instance = HandleHash(info.instance_handle);
      h_.on_data(buffer_, si);
    }
  }
  void on_requested_deadline_missed(dds::DataReader*, const dds::RequestedDeadlineMissedStatus& status) override {
    if (h_.on_deadline_missed) h_.on_deadline_missed(HandleHash(status.last_instance_handle));
  }

 private:
  const idl::RecordTypeInfo& type_;
  RawHandlers h_;
  void* buffer_ = nullptr;
  std::mutex mu_;
  dds::Subscriber* sub_ = nullptr;
  dds::DataReader* reader_ = nullptr;
};

}  // namespace

FastDdsBus::FastDdsBus(const FastDdsBusOptions& options) {
  setenv("SKIP_DEFAULT_XML_FILE", "1", 0);
  const std::string file = options.qos_file.empty() ? DefaultQosFile() : options.qos_file;
  LoadProfilesOnce(file);
  auto* factory = dds::DomainParticipantFactory::get_instance();
  dds::DomainParticipantQos pqos;
  if (factory->get_participant_qos_from_profile(options.participant_profile, pqos) != ReturnCode_t::RETCODE_OK) {
    throw Error(file + ": no participant profile '" + options.participant_profile + "'");
  }
  if (!options.participant_name.empty()) pqos.name(options.participant_name);
  participant_ = options.discovery_listener == nullptr
                     ? factory->create_participant(options.domain, pqos)
                     : factory->create_participant(options.domain, pqos, options.discovery_listener,
                                                   dds::StatusMask::none());
  if (participant_ == nullptr) throw Error("cannot create a DDS participant on domain " + std::to_string(options.domain));
  publisher_ = participant_->create_publisher(dds::PUBLISHER_QOS_DEFAULT);
  subscriber_ = participant_->create_subscriber(dds::SUBSCRIBER_QOS_DEFAULT);
  if (publisher_ == nullptr || subscriber_ == nullptr) throw Error("cannot create DDS publisher/subscriber");
}

FastDdsBus::~FastDdsBus() {
  if (participant_ != nullptr) {
    participant_->delete_contained_entities();
    dds::DomainParticipantFactory::get_instance()->delete_participant(participant_);
  }
}

dds::Topic* FastDdsBus::TopicFor(const TopicSpec& topic, const idl::RecordTypeInfo& type) {
  std::lock_guard<std::mutex> lock(mu_);
  auto it = topics_.find(topic.name);
  if (it != topics_.end()) return it->second;
  if (participant_->find_type(type.dds_type_name).empty()) {
    dds::TypeSupport ts(type.make_pubsub_type());
    if (ts.register_type(participant_) != ReturnCode_t::RETCODE_OK) {
      throw Error(std::string("cannot register type ") + type.dds_type_name);
    }
  }
  dds::Topic* t = participant_->create_topic(std::string(topic.name), type.dds_type_name, dds::TOPIC_QOS_DEFAULT);
  if (t == nullptr) throw Error("cannot create topic " + std::string(topic.name));
  topics_.emplace(std::string(topic.name), t);
  return t;
}

std::unique_ptr<RawWriter> FastDdsBus::CreateWriter(const TopicSpec& topic, const idl::RecordTypeInfo& type) {
  dds::Topic* t = TopicFor(topic, type);
  dds::DataWriter* w = publisher_->create_datawriter_with_profile(t, std::string(topic.profile));
  if (w == nullptr) {
    throw Error("cannot create a writer for " + std::string(topic.name) + " with QoS profile '" +
                std::string(topic.profile) + "'");
  }
  return std::make_unique<FastWriter>(publisher_, w);
}

std::unique_ptr<RawReader> FastDdsBus::CreateReader(const TopicSpec& topic, const idl::RecordTypeInfo& type,
                                                    RawHandlers handlers) {
  dds::Topic* t = TopicFor(topic, type);
  auto reader = std::make_unique<FastReader>(type, std::move(handlers));
  dds::DataReader* r =
      subscriber_->create_datareader_with_profile(t, std::string(topic.profile), reader.get(), dds::StatusMask::all());
  if (r == nullptr) {
    throw Error("cannot create a reader for " + std::string(topic.name) + " with QoS profile '" +
                std::string(topic.profile) + "'");
  }
  reader->Attach(subscriber_, r);
  return reader;
}

}  // namespace groundcell
