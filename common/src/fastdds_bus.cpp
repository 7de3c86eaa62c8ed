#include "groundcell/fastdds_bus.hpp"

#include <fastdds/dds/domain/DomainParticipant.hpp>
#include <fastdds/dds/domain/DomainParticipantFactory.hpp>
#include <fastdds/dds/log/Log.hpp>
#include <fastdds/dds/log/StdoutErrConsumer.hpp>
#include <fastdds/dds/publisher/DataWriter.hpp>
#include <fastdds/dds/publisher/DataWriterListener.hpp>
#include <fastdds/dds/publisher/Publisher.hpp>
#include <fastdds/dds/subscriber/DataReader.hpp>
#include <fastdds/dds/subscriber/DataReaderListener.hpp>
#include <fastdds/dds/subscriber/SampleInfo.hpp>
#include <fastdds/dds/subscriber/Subscriber.hpp>
#include <fastdds/dds/topic/Topic.hpp>
#include <fastdds/dds/topic/TypeSupport.hpp>

#include <atomic>
#include <cstdlib>
#include <memory>
#include <set>

#include "groundcell/clock.hpp"
#include "groundcell/qos.hpp"
#include "groundcell/spans.hpp"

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
  if (loaded.empty()) {
    // Fast DDS logs to stdout by default, where a command's own output goes (`say` prints JSON):
    // every entry of its log to stderr instead
    eprosima::fastdds::dds::Log::ClearConsumers();
    auto to_stderr = std::make_unique<eprosima::fastdds::dds::StdoutErrConsumer>();
    to_stderr->stderr_threshold(eprosima::fastdds::dds::Log::Kind::Info);
    eprosima::fastdds::dds::Log::RegisterConsumer(std::move(to_stderr));
  }
  if (loaded.count(file) != 0) return;
  if (dds::DomainParticipantFactory::get_instance()->load_XML_profiles_file(file) != ReturnCode_t::RETCODE_OK) {
    throw Error(file + ": Fast DDS could not load the QoS profiles (see its log above)");
  }
  loaded.insert(file);
}

/** Where the capturing type support puts the bytes it deserializes on this thread; null: nowhere. */
thread_local std::string* t_capture = nullptr;

/**
 * A record type's Fast DDS type support with one addition: when the reading thread asked for it
 * (t_capture), deserialize() also keeps the sample's serialized bytes, exactly as they arrived.
 * Everything else is the generated type support's.
 */
class CapturingType : public dds::TopicDataType {
 public:
  explicit CapturingType(dds::TopicDataType* inner) : inner_(inner) {
    setName(inner_->getName());
    m_typeSize = inner_->m_typeSize;
    m_isGetKeyDefined = inner_->m_isGetKeyDefined;
  }
  bool serialize(void* data, eprosima::fastrtps::rtps::SerializedPayload_t* payload) override {
    return inner_->serialize(data, payload);
  }
  bool deserialize(eprosima::fastrtps::rtps::SerializedPayload_t* payload, void* data) override {
    if (t_capture != nullptr) t_capture->assign(reinterpret_cast<const char*>(payload->data), payload->length);
    return inner_->deserialize(payload, data);
  }
  std::function<uint32_t()> getSerializedSizeProvider(void* data) override { return inner_->getSerializedSizeProvider(data); }
  void* createData() override { return inner_->createData(); }
  void deleteData(void* data) override { inner_->deleteData(data); }
  bool getKey(void* data, eprosima::fastrtps::rtps::InstanceHandle_t* handle, bool force_md5) override {
    return inner_->getKey(data, handle, force_md5);
  }
  bool is_bounded() const override { return inner_->is_bounded(); }
  bool is_plain() const override { return inner_->is_plain(); }
  bool construct_sample(void* memory) const override { return inner_->construct_sample(memory); }

 private:
  std::unique_ptr<dds::TopicDataType> inner_;
};

/** "input gc/intent: writer 361046230.0 matched (1 now)": a match change, for the service log. */
std::string MatchLine(std::string_view dir, std::string_view topic, std::string_view peer,
                      const eprosima::fastrtps::rtps::InstanceHandle_t& remote, int change, int current) {
  return std::string(dir) + " " + std::string(topic) + ": " + std::string(peer) + " " +
         ParticipantTag(remote.value) + (change > 0 ? " matched (" : " unmatched (") + std::to_string(current) +
         " now)";
}

class FastWriter : public RawWriter, public dds::DataWriterListener {
 public:
  FastWriter(dds::Publisher* pub, std::string topic, std::function<void(const std::string&)> log)
      : pub_(pub), topic_(std::move(topic)), log_(std::move(log)), write_span_(topic_ + " write") {}
  ~FastWriter() override {
    if (w_ != nullptr) {
      w_->set_listener(nullptr);
      pub_->delete_datawriter(w_);
    }
  }
  void Attach(dds::DataWriter* w) { w_ = w; }
  void on_publication_matched(dds::DataWriter*, const dds::PublicationMatchedStatus& st) override {
    if (log_ && st.current_count_change != 0) {
      log_(MatchLine("output", topic_, "reader", st.last_subscription_handle, st.current_count_change, st.current_count));
    }
  }
  bool Write(const void* sample) override {
    const int64_t start = spans::Enabled() ? spans::NowNs() : 0;
    const bool ok = w_->write(const_cast<void*>(sample));
    if (start != 0) spans::Record(write_span_, spans::NowNs() - start);
    return ok;
  }
  bool WriteStamped(const void* sample, int64_t source_wall_ns) override {
    const eprosima::fastrtps::Time_t at(static_cast<int32_t>(source_wall_ns / 1'000'000'000),
                                        static_cast<uint32_t>(source_wall_ns % 1'000'000'000));
    return w_->write_w_timestamp(const_cast<void*>(sample), dds::HANDLE_NIL, at) == ReturnCode_t::RETCODE_OK;
  }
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
  std::string topic_;
  std::function<void(const std::string&)> log_;
  dds::DataWriter* w_ = nullptr;
  std::string write_span_;  // "gc/intent write": the time write() takes (serialization, sending)
};

class FastReader : public RawReader, public dds::DataReaderListener {
 public:
  FastReader(const idl::RecordTypeInfo& type, RawHandlers h, std::string topic,
             std::function<void(const std::string&)> log)
      : type_(type),
        h_(std::move(h)),
        topic_(std::move(topic)),
        log_(std::move(log)),
        transport_span_(topic_ + " transport"),
        take_span_(topic_ + " take") {
    buffer_ = type_.create();
  }
  void on_subscription_matched(dds::DataReader*, const dds::SubscriptionMatchedStatus& st) override {
    if (st.current_count_change > 0) last_match_wall_ns_ = WallNowNs();
    if (log_ && st.current_count_change != 0) {
      log_(MatchLine("input", topic_, "writer", st.last_publication_handle, st.current_count_change, st.current_count));
    }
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
  int64_t LastWriterMatchWallNs() const override { return last_match_wall_ns_; }
  uint64_t SamplesLost() const override { return lost_; }
  void on_sample_lost(dds::DataReader*, const dds::SampleLostStatus& st) override {
    lost_ = static_cast<uint64_t>(st.total_count);
    // at most one line a second: a burst loses thousands
    const int64_t now = WallNowNs();
    if (log_ && now - lost_logged_wall_ns_ >= 1'000'000'000) {
      lost_logged_wall_ns_ = now;
      log_("input " + topic_ + ": " + std::to_string(lost_) +
           " samples lost in all (a writer removed them from its history before they reached this reader)");
    }
  }
  void on_data_available(dds::DataReader* reader) override {
    std::lock_guard<std::mutex> lock(mu_);
    dds::SampleInfo info;
    t_capture = h_.want_cdr ? &cdr_ : nullptr;
    const bool timed = spans::Enabled();
    int64_t take_start = timed ? spans::NowNs() : 0;
    while (reader->take_next_sample(buffer_, &info) == ReturnCode_t::RETCODE_OK) {
      if (!info.valid_data || !h_.on_data) {
        if (timed) take_start = spans::NowNs();
        continue;
      }
      if (timed) {
        // write() at the source to the receive thread's arrival (same host: one wall clock), then
        // the take: history, deserialization
        spans::Record(transport_span_, info.reception_timestamp.to_ns() - info.source_timestamp.to_ns());
        spans::Record(take_span_, spans::NowNs() - take_start);
      }
      SampleInfo si;
      si.source_wall_ns = info.source_timestamp.to_ns();
      si.instance = HandleHash(info.instance_handle);
      if (h_.want_cdr) si.cdr = cdr_;
      h_.on_data(buffer_, si);
      cdr_.clear();
      if (timed) take_start = spans::NowNs();
    }
    t_capture = nullptr;
  }
  void on_requested_deadline_missed(dds::DataReader*, const dds::RequestedDeadlineMissedStatus& status) override {
    if (h_.on_deadline_missed) h_.on_deadline_missed(HandleHash(status.last_instance_handle));
  }

 private:
  const idl::RecordTypeInfo& type_;
  RawHandlers h_;
  std::string topic_;
  std::function<void(const std::string&)> log_;
  void* buffer_ = nullptr;
  std::string cdr_;  // the bytes of the sample just taken, when the handlers want them
  std::mutex mu_;
  dds::Subscriber* sub_ = nullptr;
  dds::DataReader* reader_ = nullptr;
  std::atomic<int64_t> last_match_wall_ns_{0};
  std::atomic<uint64_t> lost_{0};
  int64_t lost_logged_wall_ns_ = 0;  // listener thread only
  std::string transport_span_;      // "gc/candidate transport"
  std::string take_span_;           // "gc/candidate take"
};

}  // namespace

std::string ParticipantTag(const unsigned char* p) {
  const uint32_t pid = p[4] | (p[5] << 8) | (p[6] << 16) | (static_cast<uint32_t>(p[7]) << 24);
  const uint32_t id = p[8] | (p[9] << 8) | (p[10] << 16) | (static_cast<uint32_t>(p[11]) << 24);
  return std::to_string(pid) + "." + std::to_string(id);
}

FastDdsBus::FastDdsBus(const FastDdsBusOptions& options)
    : observer_(options.observer), match_log_(options.match_log) {
  setenv("SKIP_DEFAULT_XML_FILE", "1", 0);
  const std::string file = options.qos_file.empty() ? DefaultQosFile() : options.qos_file;
  LoadProfilesOnce(file);
  auto* factory = dds::DomainParticipantFactory::get_instance();
  dds::DomainParticipantQos pqos;
  if (factory->get_participant_qos_from_profile(options.participant_profile, pqos) != ReturnCode_t::RETCODE_OK) {
    throw Error(file + ": no participant profile '" + options.participant_profile + "'");
  }
  if (!options.participant_name.empty()) pqos.name(options.participant_name);
  for (const auto& [name, value] : FastDdsSecurityProperties(options.security)) {
    pqos.properties().properties().emplace_back(name, value);
  }
  participant_ = options.discovery_listener == nullptr
                     ? factory->create_participant(options.domain, pqos)
                     : factory->create_participant(options.domain, pqos, options.discovery_listener,
                                                   dds::StatusMask::none());
  if (participant_ == nullptr && options.security.secure()) {
    throw Error("cannot create a secure DDS participant on domain " + std::to_string(options.domain) + " as '" +
                options.security.name + "' of " + options.security.pki_dir +
                ": its certificate, key or permissions were refused (revoked, expired, not signed by this CA, "
                "or the domain is outside the governance); `groundcell pki list` tells which");
  }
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
    dds::TypeSupport ts(new CapturingType(type.make_pubsub_type()));
    if (ts.register_type(participant_) != ReturnCode_t::RETCODE_OK) {
      throw Error(std::string("cannot register type ") + type.dds_type_name);
    }
  }
  dds::Topic* t = participant_->create_topic(std::string(topic.name), type.dds_type_name, dds::TOPIC_QOS_DEFAULT);
  if (t == nullptr) throw Error("cannot create topic " + std::string(topic.name));
  topics_.emplace(std::string(topic.name), t);
  return t;
}

dds::Publisher* FastDdsBus::PublisherIn(const std::string& partition) {
  if (partition.empty()) return publisher_;
  std::lock_guard<std::mutex> lock(mu_);
  auto it = partition_publishers_.find(partition);
  if (it != partition_publishers_.end()) return it->second;
  dds::PublisherQos q = dds::PUBLISHER_QOS_DEFAULT;
  q.partition().push_back(partition.c_str());
  dds::Publisher* p = participant_->create_publisher(q);
  if (p == nullptr) throw Error("cannot create a DDS publisher in partition '" + partition + "'");
  partition_publishers_.emplace(partition, p);
  return p;
}

dds::Subscriber* FastDdsBus::SubscriberIn(const std::string& partition) {
  if (partition.empty()) return subscriber_;
  std::lock_guard<std::mutex> lock(mu_);
  auto it = partition_subscribers_.find(partition);
  if (it != partition_subscribers_.end()) return it->second;
  dds::SubscriberQos q = dds::SUBSCRIBER_QOS_DEFAULT;
  q.partition().push_back(partition.c_str());
  dds::Subscriber* s = participant_->create_subscriber(q);
  if (s == nullptr) throw Error("cannot create a DDS subscriber in partition '" + partition + "'");
  partition_subscribers_.emplace(partition, s);
  return s;
}

std::unique_ptr<RawWriter> FastDdsBus::CreateWriter(const TopicSpec& topic, const idl::RecordTypeInfo& type,
                                                    const std::string& partition) {
  dds::Topic* t = TopicFor(topic, type);
  dds::Publisher* publisher = PublisherIn(partition);
  auto writer = std::make_unique<FastWriter>(publisher, std::string(topic.name), match_log_);
  dds::DataWriter* w = publisher->create_datawriter_with_profile(
      t, std::string(topic.profile), match_log_ ? writer.get() : nullptr, dds::StatusMask::publication_matched());
  if (w == nullptr) {
    throw Error("cannot create a writer for " + std::string(topic.name) + " with QoS profile '" +
                std::string(topic.profile) + "'" + (partition.empty() ? "" : " in partition '" + partition + "'"));
  }
  writer->Attach(w);
  return writer;
}

std::unique_ptr<RawReader> FastDdsBus::CreateReader(const TopicSpec& topic, const idl::RecordTypeInfo& type,
                                                    RawHandlers handlers) {
  dds::Topic* t = TopicFor(topic, type);
  const std::string partition = handlers.partition;
  dds::Subscriber* subscriber = SubscriberIn(partition);
  auto reader = std::make_unique<FastReader>(type, std::move(handlers), std::string(topic.name), match_log_);
  dds::DataReader* r = nullptr;
  if (observer_) {
    dds::DataReaderQos q;
    if (subscriber->get_datareader_qos_from_profile(std::string(topic.profile), q) != ReturnCode_t::RETCODE_OK) {
      throw Error("no reader QoS profile '" + std::string(topic.profile) + "' for " + std::string(topic.name));
    }
    q.lifespan().duration = eprosima::fastrtps::c_TimeInfinite;
    r = subscriber->create_datareader(t, q, reader.get(), dds::StatusMask::all());
  } else {
    r = subscriber->create_datareader_with_profile(t, std::string(topic.profile), reader.get(),
                                                    dds::StatusMask::all());
  }
  if (r == nullptr) {
    throw Error("cannot create a reader for " + std::string(topic.name) + " with QoS profile '" +
                std::string(topic.profile) + "'" + (partition.empty() ? "" : " in partition '" + partition + "'"));
  }
  reader->Attach(subscriber, r);
  return reader;
}

}  // namespace groundcell
