// `groundcell record TOPIC... -o FILE.mcap`: records topics of a running mesh into an MCAP file,
// as the ledger does (groundcell/recording.hpp). `groundcell echo FILE.mcap`: prints what a
// recording holds as JSON lines, or with --summary what each topic takes.
#include <signal.h>

#include <algorithm>
#include <chrono>
#include <filesystem>
#include <cstdio>
#include <map>
#include <mutex>
#include <set>

#include "commands.hpp"
#include "groundcell/clock.hpp"
#include "groundcell/error.hpp"
#include "groundcell/fastdds_bus.hpp"
#include "groundcell/hashing.hpp"
#include "groundcell/heartbeats.hpp"
#include "groundcell/recording.hpp"
#include "ledger_core.hpp"

namespace groundcell::cli {

namespace {

/** The records of `r` that `topics` selects (all when empty), in file order. */
std::vector<const RecordedMessage*> Selected(const Recording& r, const std::vector<std::string>& topics) {
  const std::set<std::string> want(topics.begin(), topics.end());
  std::vector<const RecordedMessage*> out;
  for (const RecordedMessage& m : r.messages) {
    if (want.empty() || want.count(m.topic) != 0) out.push_back(&m);
  }
  return out;
}

}  // namespace

int EchoFile(const EchoFileOptions& o) {
  try {
    for (const std::string& t : o.topics) {
      if (FindTopic(t) == nullptr) throw Error("unknown topic '" + t + "' (groundcell topics lists them)");
    }
    const mcap::File raw = mcap::ReadFile(o.file, o.unfinished);
    if (!raw.finished) {
      std::fprintf(stderr, "groundcell echo: %s is unfinished (its recorder was stopped before it closed it); "
                           "showing its %zu whole records\n", o.file.c_str(), raw.messages.size());
    }
    const Recording r = RecordingOf(raw, o.file);
    const std::vector<const RecordedMessage*> picked = Selected(r, o.topics);
    if (o.summary) {
      struct Row {
        size_t count = 0, cdr = 0, jsonl = 0;
      };
      std::map<std::string, Row> rows;
      Row all;
      for (const RecordedMessage* m : picked) {
        void* sample = m->type->create();
        DecodeRecord(*m, sample);
        const size_t line = ledger::LedgerLine(m->topic, *m->type, sample, m->log_wall_ns).size() + 1;
        m->type->destroy(sample);
        for (Row* row : {&rows[m->topic], &all}) {
          ++row->count;
          row->cdr += m->cdr.size();
          row->jsonl += line;
        }
      }
      std::printf("%-22s %8s %12s %14s\n", "topic", "records", "CDR bytes", "as JSON lines");
      for (const auto& [topic, row] : rows) {
        std::printf("%-22s %8zu %12zu %14zu\n", topic.c_str(), row.count, row.cdr, row.jsonl);
      }
      std::printf("%-22s %8zu %12zu %14zu\n", "all", all.count, all.cdr, all.jsonl);
      std::error_code ec;
      const auto size = std::filesystem::file_size(o.file, ec);
      std::printf("file: %llu bytes (zstd chunks, indexes and summary): %.1f %% of the JSON lines\n",
                  static_cast<unsigned long long>(size), all.jsonl == 0 ? 0.0 : 100.0 * static_cast<double>(size) / static_cast<double>(all.jsonl));
      return 0;
    }
    int printed = 0;
    for (const RecordedMessage* m : picked) {
      if (o.count > 0 && printed >= o.count) break;
      void* sample = m->type->create();
      DecodeRecord(*m, sample);
      nlohmann::ordered_json j;
      j["topic"] = m->topic;
      j["type"] = m->type->name;
      j["hash"] = CanonicalRecordHash(*m->type, sample);
      j["received_wall_ns"] = m->log_wall_ns;
      j["published_wall_ns"] = m->publish_wall_ns;
      j["record"] = m->type->to_json(sample, o.canonical);
      m->type->destroy(sample);
      const std::string line = j.dump(-1, ' ', false, nlohmann::json::error_handler_t::replace);
      std::fwrite(line.data(), 1, line.size(), stdout);
      std::fputc('\n', stdout);
      ++printed;
    }
    if (o.count > 0 && printed < o.count) {
      std::fprintf(stderr, "groundcell echo: %s holds %d of the %d records asked for\n", o.file.c_str(), printed, o.count);
      return 1;
    }
    return 0;
  } catch (const Error& e) {
    std::fprintf(stderr, "groundcell echo: %s\n", e.what());
    return 2;
  }
}

int Record(const RecordOptions& o) {
  std::vector<const TopicSpec*> topics;
  for (const std::string& name : o.topics) {
    const TopicSpec* t = FindTopic(name);
    if (t == nullptr) {
      std::fprintf(stderr, "groundcell record: unknown topic '%s' (groundcell topics lists them)\n", name.c_str());
      return 2;
    }
    if (std::find(topics.begin(), topics.end(), t) == topics.end()) topics.push_back(t);
  }
  if (o.all) {
    for (const TopicSpec* t : AllTopics()) {
      if (std::find(topics.begin(), topics.end(), t) == topics.end()) topics.push_back(t);
    }
  }
  if (topics.empty()) {
    std::fprintf(stderr, "groundcell record: name the topics to record (or --all)\n");
    return 2;
  }
  sigset_t set;
  sigemptyset(&set);
  sigaddset(&set, SIGINT);
  sigaddset(&set, SIGTERM);
  pthread_sigmask(SIG_BLOCK, &set, nullptr);
  try {
    // written beside, renamed into place once closed: FILE is never a half-written recording
    const std::string partial = o.out + ".partial";
    std::mutex mu;
    uint64_t recorded = 0;
    {
      RecordingWriter rec(partial);
      for (const TopicSpec* t : topics) rec.AddTopic(*t, *idl::FindRecordType(t->type));
      FastDdsBusOptions bo{o.domain, o.qos_file, "groundcell.participant", "record"};
      bo.security = o.security;
      FastDdsBus bus(bo);
      std::vector<Subscription> subs;
      for (const TopicSpec* t : topics) {
        RawHandlers h;
        h.want_cdr = true;
        h.partition = ObserverPartition(*t);
        h.on_data = [&, t](const void*, const SampleInfo& info) {
          std::lock_guard<std::mutex> lock(mu);
          if (o.count > 0 && recorded >= static_cast<uint64_t>(o.count)) return;
          rec.Write(t->name, info.cdr, WallNowNs(), info.source_wall_ns);
          ++recorded;
        };
        subs.push_back(bus.CreateReader(*t, *idl::FindRecordType(t->type), std::move(h)));
      }
      std::fprintf(stderr, "groundcell record: recording %zu topics into %s (Ctrl-C ends it)\n", topics.size(),
                   o.out.c_str());
      const auto start = std::chrono::steady_clock::now();
      for (;;) {
        timespec ts{0, 100 * 1000 * 1000};
        if (sigtimedwait(&set, nullptr, &ts) > 0) break;
        std::lock_guard<std::mutex> lock(mu);
        rec.FlushIfOlder(WallNowNs(), 1'000'000'000);
        if (o.count > 0 && recorded >= static_cast<uint64_t>(o.count)) break;
        if (o.duration_s > 0 && std::chrono::steady_clock::now() - start > std::chrono::duration<double>(o.duration_s)) break;
      }
      subs.clear();
      std::lock_guard<std::mutex> lock(mu);
      rec.Close({{"recorder", {{"command", "groundcell record"}, {"records", std::to_string(recorded)}}}});
    }
    std::error_code ec;
    std::filesystem::rename(partial, o.out, ec);
    if (ec) throw Error(o.out + ": cannot move the recording into place (" + ec.message() + ")");
    std::printf("recorded %llu records into %s\n", static_cast<unsigned long long>(recorded), o.out.c_str());
    return 0;
  } catch (const Error& e) {
    std::error_code ec;
    std::filesystem::remove(o.out + ".partial", ec);  // nothing half-written stays behind
    std::fprintf(stderr, "groundcell record: %s\n", e.what());
    return 1;
  }
}

}  // namespace groundcell::cli
