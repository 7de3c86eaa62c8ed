// `groundcell discovery`: what DDS discovery sees on a domain, as JSON lines: every participant,
// reader and writer found, changed or lost, with its participant's name and GUID prefix. This is
// how an integrator sees a half-connected process (its participant is there, its endpoints are
// not) or a lease that expired.
#include <signal.h>

#include <fastdds/dds/domain/DomainParticipantListener.hpp>
#include <fastdds/rtps/participant/ParticipantDiscoveryInfo.h>
#include <fastdds/rtps/reader/ReaderDiscoveryInfo.h>
#include <fastdds/rtps/writer/WriterDiscoveryInfo.h>

#include <chrono>
#include <cstdio>
#include <map>
#include <mutex>
#include <sstream>

#include <nlohmann/json.hpp>

#include "commands.hpp"
#include "groundcell/clock.hpp"
#include "groundcell/error.hpp"
#include "groundcell/fastdds_bus.hpp"

namespace groundcell::cli {

namespace {

namespace rtps = eprosima::fastrtps::rtps;

std::string PrefixOf(const rtps::GUID_t& g) {
  std::ostringstream s;
  s << g.guidPrefix;
  return s.str();
}

class Printer : public eprosima::fastdds::dds::DomainParticipantListener {
 public:
  explicit Printer(int64_t start_ns) : start_ns_(start_ns) {}

  void on_participant_discovery(eprosima::fastdds::dds::DomainParticipant*,
                                rtps::ParticipantDiscoveryInfo&& info) override {
    static const char* kinds[] = {"participant_discovered", "participant_changed", "participant_removed",
                                  "participant_dropped"};
    std::lock_guard<std::mutex> lock(mu_);
    const std::string prefix = PrefixOf(info.info.m_guid);
    names_[prefix] = info.info.m_participantName.to_string();
    Print(kinds[static_cast<int>(info.status) % 4], prefix, "");
  }
  void on_subscriber_discovery(eprosima::fastdds::dds::DomainParticipant*, rtps::ReaderDiscoveryInfo&& info) override {
    static const char* kinds[] = {"reader_discovered", "reader_changed", "reader_removed"};
    std::lock_guard<std::mutex> lock(mu_);
    Print(kinds[static_cast<int>(info.status) % 3], PrefixOf(info.info.guid()), info.info.topicName().to_string());
  }
  void on_publisher_discovery(eprosima::fastdds::dds::DomainParticipant*, rtps::WriterDiscoveryInfo&& info) override {
    static const char* kinds[] = {"writer_discovered", "writer_changed", "writer_removed"};
    std::lock_guard<std::mutex> lock(mu_);
    Print(kinds[static_cast<int>(info.status) % 3], PrefixOf(info.info.guid()), info.info.topicName().to_string());
  }

 private:
  void Print(const char* event, const std::string& prefix, const std::string& topic) {
    nlohmann::ordered_json j;
    j["t_ms"] = static_cast<double>(MonotonicNowNs() - start_ns_) / 1e6;
    j["event"] = event;
    const auto it = names_.find(prefix);
    j["participant"] = it == names_.end() ? "" : it->second;
    j["guid_prefix"] = prefix;
    if (!topic.empty()) j["topic"] = topic;
    std::printf("%s\n", j.dump().c_str());
    std::fflush(stdout);
  }

  int64_t start_ns_;
  std::mutex mu_;
  std::map<std::string, std::string> names_;
};

}  // namespace

int Discovery(const DiscoveryOptions& o) {
  sigset_t set;
  sigemptyset(&set);
  sigaddset(&set, SIGINT);
  sigaddset(&set, SIGTERM);
  pthread_sigmask(SIG_BLOCK, &set, nullptr);
  Printer printer(MonotonicNowNs());
  try {
    FastDdsBusOptions bo{o.domain, o.qos_file, "groundcell.participant", "discovery"};
    bo.security = o.security;
    bo.discovery_listener = &printer;
    FastDdsBus bus(bo);
    const auto start = std::chrono::steady_clock::now();
    for (;;) {
      timespec ts{0, 50 * 1000 * 1000};
      if (sigtimedwait(&set, nullptr, &ts) > 0) break;
      if (o.timeout_s > 0 && std::chrono::steady_clock::now() - start > std::chrono::duration<double>(o.timeout_s)) {
        break;
      }
    }
  } catch (const Error& e) {
    std::fprintf(stderr, "groundcell discovery: %s\n", e.what());
    return 1;
  }
  return 0;
}

}  // namespace groundcell::cli
