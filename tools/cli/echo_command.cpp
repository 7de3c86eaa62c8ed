#include <signal.h>

#include <atomic>
#include <chrono>
#include <condition_variable>
#include <cstdio>
#include <mutex>

#include "commands.hpp"
#include "groundcell/error.hpp"
#include "groundcell/fastdds_bus.hpp"
#include "groundcell/heartbeats.hpp"
#include "groundcell/hashing.hpp"
#include "groundcell/qos.hpp"

namespace groundcell::cli {

int Echo(const EchoOptions& o) {
  const TopicSpec* topic = FindTopic(o.topic);
  if (topic == nullptr) {
    std::fprintf(stderr, "groundcell echo: unknown topic '%s'; known topics:\n", o.topic.c_str());
    for (const TopicSpec* t : AllTopics()) std::fprintf(stderr, "  %s\n", std::string(t->name).c_str());
    return 2;
  }
  const idl::RecordTypeInfo* type = idl::FindRecordType(topic->type);
  GC_DEMAND(type != nullptr);

  sigset_t set;
  sigemptyset(&set);
  sigaddset(&set, SIGINT);
  sigaddset(&set, SIGTERM);
  pthread_sigmask(SIG_BLOCK, &set, nullptr);

  std::mutex mu;
  std::condition_variable cv;
  int received = 0;
  try {
    FastDdsBusOptions bo{o.domain, o.qos_file, "groundcell.participant", "echo"};
    bo.security = o.security;
    FastDdsBus bus(bo);
    RawHandlers h;
    h.on_data = [&](const void* sample, const SampleInfo&) {
      std::lock_guard<std::mutex> lock(mu);
      if (o.count > 0 && received >= o.count) return;
      const std::string line = CanonicalDump(type->to_json(sample, o.canonical));
      std::fwrite(line.data(), 1, line.size(), stdout);
      std::fputc('\n', stdout);
      std::fflush(stdout);
      ++received;
      cv.notify_all();
    };
    h.partition = ObserverPartition(*topic);
    Subscription sub = bus.CreateReader(*topic, *type, std::move(h));
    const auto start = std::chrono::steady_clock::now();
    for (;;) {
      timespec ts{0, 50 * 1000 * 1000};
      if (sigtimedwait(&set, nullptr, &ts) > 0) break;
      {
        std::lock_guard<std::mutex> lock(mu);
        if (o.count > 0 && received >= o.count) break;
      }
      if (o.timeout_s > 0 &&
          std::chrono::steady_clock::now() - start > std::chrono::duration<double>(o.timeout_s)) {
        break;
      }
    }
  } catch (const Error& e) {
    std::fprintf(stderr, "groundcell echo: %s\n", e.what());
    return 1;
  }
  if (o.count > 0 && received < o.count) {
    std::fprintf(stderr, "groundcell echo: received %d of %d records on %s\n", received, o.count, o.topic.c_str());
    return 1;
  }
  return 0;
}

int Topics(const std::string& qos_file, bool markdown) {
  try {
    const QosLibrary lib = QosLibrary::LoadFastDdsXml(qos_file);
    if (markdown) {
      std::fputs(TopicQosTable(lib).c_str(), stdout);
      return 0;
    }
    for (const TopicSpec* t : AllTopics()) {
      const QosProfile* w = lib.Writer(std::string(t->profile));
      if (w == nullptr) throw Error(qos_file + ": no profile '" + std::string(t->profile) + "'");
      std::printf("%-22s %-20s %-14s deadline %s, lifespan %s\n", std::string(t->name).c_str(),
                  std::string(t->type).c_str(), std::string(t->profile).c_str(), FormatDuration(w->deadline).c_str(),
                  FormatDuration(w->lifespan).c_str());
    }
    return 0;
  } catch (const Error& e) {
    std::fprintf(stderr, "groundcell topics: %s\n", e.what());
    return 2;
  }
}

}  // namespace groundcell::cli
