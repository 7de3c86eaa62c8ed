#include "pingpong.hpp"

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
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <condition_variable>
#include <cstdio>
#include <filesystem>
#include <mutex>
#include <thread>
#include <vector>

#include "gcidl_fast/opsPubSubTypes.h"
#include "groundcell/clock.hpp"
#include "groundcell/qos.hpp"

namespace fdds = eprosima::fastdds::dds;
using groundcell::BenchRecord;

namespace groundcell::bench {

namespace {

/** A participant of the product's profile on `domain` with BenchRecord registered as `type_name`. */
fdds::DomainParticipant* BenchParticipant(int domain, std::string& type_name) {
  auto* f = fdds::DomainParticipantFactory::get_instance();
  f->load_XML_profiles_file(groundcell::DefaultQosFile());
  fdds::DomainParticipantQos pq;
  f->get_participant_qos_from_profile("groundcell.participant", pq);
  fdds::DomainParticipant* p = f->create_participant(domain, pq);
  fdds::TypeSupport ts(new groundcell::BenchRecordPubSubType());
  ts.register_type(p);
  type_name = ts.get_type_name();
  return p;
}

class RawPingPong : public PingPong, public fdds::DataReaderListener {
 public:
  RawPingPong(int domain, bool echo) {
    std::string type_name;
    participant_ = BenchParticipant(domain, type_name);
    fdds::Topic* ping = participant_->create_topic("gc/bench/ping", type_name, fdds::TOPIC_QOS_DEFAULT);
    fdds::Topic* pong = participant_->create_topic("gc/bench/pong", type_name, fdds::TOPIC_QOS_DEFAULT);
    publisher_ = participant_->create_publisher(fdds::PUBLISHER_QOS_DEFAULT);
    subscriber_ = participant_->create_subscriber(fdds::SUBSCRIBER_QOS_DEFAULT);
    writer_ = publisher_->create_datawriter_with_profile(echo ? pong : ping, "bench");
    reader_ = subscriber_->create_datareader_with_profile(echo ? ping : pong, "bench", this);
  }
  ~RawPingPong() override {
    reader_->set_listener(nullptr);
    participant_->delete_contained_entities();
    fdds::DomainParticipantFactory::get_instance()->delete_participant(participant_);
  }
  void Send(const BenchRecord& r) override { writer_->write(const_cast<BenchRecord*>(&r)); }
  int Matched() override {
    fdds::PublicationMatchedStatus st;
    writer_->get_publication_matched_status(st);
    return st.current_count;
  }
  void on_data_available(fdds::DataReader* reader) override {
    fdds::SampleInfo info;
    while (reader->take_next_sample(&buffer_, &info) == ReturnCode_t::RETCODE_OK) {
      if (info.valid_data) on_receive(buffer_);
    }
  }

 private:
  fdds::DomainParticipant* participant_ = nullptr;
  fdds::Publisher* publisher_ = nullptr;
  fdds::Subscriber* subscriber_ = nullptr;
  fdds::DataWriter* writer_ = nullptr;
  fdds::DataReader* reader_ = nullptr;
  BenchRecord buffer_;
};

/** A participant that only reads gc/bench/ping and gc/bench/pong: one more matched reader for each writer. */
class RawListener : public fdds::DataReaderListener {
 public:
  explicit RawListener(int domain) {
    std::string type_name;
    participant_ = BenchParticipant(domain, type_name);
    fdds::Subscriber* sub = participant_->create_subscriber(fdds::SUBSCRIBER_QOS_DEFAULT);
    for (const char* name : {"gc/bench/ping", "gc/bench/pong"}) {
      fdds::Topic* t = participant_->create_topic(name, type_name, fdds::TOPIC_QOS_DEFAULT);
      readers_.push_back(sub->create_datareader_with_profile(t, "bench", this));
    }
  }
  ~RawListener() override {
    for (auto* r : readers_) r->set_listener(nullptr);
    participant_->delete_contained_entities();
    fdds::DomainParticipantFactory::get_instance()->delete_participant(participant_);
  }
  void on_data_available(fdds::DataReader* reader) override {
    fdds::SampleInfo info;
    while (reader->take_next_sample(&buffer_, &info) == ReturnCode_t::RETCODE_OK) {
    }
  }

 private:
  fdds::DomainParticipant* participant_ = nullptr;
  std::vector<fdds::DataReader*> readers_;
  BenchRecord buffer_;
};

pid_t StartSelf(const std::string& kind, int domain) {
  const pid_t pid = ::fork();
  if (pid == 0) {
    const std::string self = std::filesystem::read_symlink("/proc/self/exe").string();
    const std::string d = std::to_string(domain);
    ::execl(self.c_str(), self.c_str(), "--echo", kind.c_str(), "--domain", d.c_str(), static_cast<char*>(nullptr));
    ::_exit(127);
  }
  return pid;
}

}  // namespace

int RunListener(int domain) {
  sigset_t set;
  sigemptyset(&set);
  sigaddset(&set, SIGTERM);
  pthread_sigmask(SIG_BLOCK, &set, nullptr);
  RawListener listener(domain);
  int sig = 0;
  sigwait(&set, &sig);
  return 0;
}

std::unique_ptr<PingPong> MakeRawPingPong(int domain, bool echo) { return std::make_unique<RawPingPong>(domain, echo); }

int RunEcho(const PingPongFactory& make, int domain) {
  sigset_t set;
  sigemptyset(&set);
  sigaddset(&set, SIGTERM);
  pthread_sigmask(SIG_BLOCK, &set, nullptr);
  auto pp = make(domain, true);
  PingPong* p = pp.get();
  pp->on_receive = [p](const BenchRecord& r) { p->Send(r); };
  int sig = 0;
  sigwait(&set, &sig);
  return 0;
}

Stats Summarize(std::vector<double> us) {
  std::sort(us.begin(), us.end());
  auto at = [&](double q) { return us[std::min(us.size() - 1, static_cast<size_t>(q * static_cast<double>(us.size())))]; };
  return {at(0.50), at(0.95), at(0.99), us.back()};
}

std::string StatsJson(const std::vector<double>& us) {
  if (us.empty()) return "null";
  const Stats s = Summarize(us);
  char b[160];
  std::snprintf(b, sizeof b, "{\"n\":%zu,\"p50\":%.1f,\"p95\":%.1f,\"p99\":%.1f,\"max\":%.1f}", us.size(), s.p50, s.p95,
                s.p99, s.max);
  return b;
}

std::vector<double> Measure(const std::string& kind, const PingPongFactory& make, int domain, size_t payload,
                            int samples, int listeners) {
  const pid_t echo = StartSelf(kind, domain);
  std::vector<pid_t> others;
  for (int i = 0; i < listeners; ++i) others.push_back(StartSelf("listener", domain));
  auto pp = make(domain, false);
  std::mutex mu;
  std::condition_variable cv;
  uint64_t got = 0;
  pp->on_receive = [&](const BenchRecord& r) {
    std::lock_guard<std::mutex> lock(mu);
    got = r.seq();
    cv.notify_one();
  };
  while (pp->Matched() < 1 + listeners) std::this_thread::sleep_for(std::chrono::milliseconds(10));
  BenchRecord rec;
  rec.channel(1);
  rec.payload().assign(payload, 0x5a);
  std::vector<double> out;
  for (int i = 1; i <= kWarmup + samples; ++i) {
    rec.seq(static_cast<uint64_t>(i));
    const int64_t t0 = groundcell::MonotonicNowNs();
    rec.sent_wall_ns(t0);
    pp->Send(rec);
    std::unique_lock<std::mutex> lock(mu);
    if (!cv.wait_for(lock, std::chrono::seconds(2), [&] { return got == static_cast<uint64_t>(i); })) {
      std::fprintf(stderr, "bench: pong %d lost (%s)\n", i, kind.c_str());
      continue;
    }
    const int64_t t1 = groundcell::MonotonicNowNs();
    if (i > kWarmup) out.push_back(static_cast<double>(t1 - t0) / 2000.0);
  }
  pp.reset();
  others.push_back(echo);
  for (const pid_t pid : others) ::kill(pid, SIGTERM);
  for (const pid_t pid : others) {
    int status = 0;
    ::waitpid(pid, &status, 0);
  }
  return out;
}

}  // namespace groundcell::bench
