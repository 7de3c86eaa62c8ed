#include "groundcell/memory_bus.hpp"

#include <algorithm>
#include <chrono>
#include <cstdint>
#include <deque>

#include "groundcell/clock.hpp"

namespace groundcell {

namespace {

/** Whether a reader in partition `reader` gets what a writer in `writer` writes ("*": every one). */
bool PartitionsMatch(const std::string& reader, const std::string& writer) { return reader == "*" || reader == writer; }

}  // namespace

struct MemoryBus::Reader {
  TopicState* topic = nullptr;
  RawHandlers handlers;
  const QosProfile* qos = nullptr;
  std::map<uint64_t, int64_t> deadline_start;  // instance -> monotonic ns of last data or last report
};

struct MemoryBus::TopicState {
  std::string name;
  const idl::RecordTypeInfo* type = nullptr;
  std::vector<std::shared_ptr<Reader>> readers;
  // transient-local history, per instance, as the writer profile keeps it
  struct Kept {
    std::shared_ptr<void> sample;
    int64_t written_ns;  // monotonic, for the writer's lifespan
    std::string partition;
  };
  std::map<uint64_t, std::deque<Kept>> history;
  const QosProfile* writer_qos = nullptr;
  size_t published = 0;
  int writers = 0;
};

class MemoryWriter : public RawWriter {
 public:
  MemoryWriter(MemoryBus& bus, MemoryBus::TopicState& t, std::string partition)
      : bus_(bus), t_(t), partition_(std::move(partition)) {}
  ~MemoryWriter() override {
    std::lock_guard<std::mutex> lock(bus_.mu_);
    --t_.writers;
  }
  bool Write(const void* sample) override {
    bus_.Deliver(t_, sample, partition_);
    return true;
  }
  int MatchedReaders() const override {
    std::lock_guard<std::mutex> lock(bus_.mu_);
    int n = 0;
    for (const auto& r : t_.readers) n += PartitionsMatch(r->handlers.partition, partition_) ? 1 : 0;
    return n;
  }

 private:
  MemoryBus& bus_;
  MemoryBus::TopicState& t_;
  std::string partition_;
};

class MemoryReader : public RawReader {
 public:
  MemoryReader(MemoryBus& bus, std::shared_ptr<MemoryBus::Reader> r) : bus_(bus), r_(std::move(r)) {}
  ~MemoryReader() override { bus_.Remove(r_.get()); }
  int MatchedWriters() const override {
    std::lock_guard<std::mutex> lock(bus_.mu_);
    return r_->topic->writers;
  }
  /** A writer's history reaches a reader in memory when either is created: nothing is ever on its way. */
  int64_t LastWriterMatchWallNs() const override { return 0; }
  /** Delivery in memory is a call: nothing is ever lost on the way. */
  uint64_t SamplesLost() const override { return 0; }

 private:
  MemoryBus& bus_;
  std::shared_ptr<MemoryBus::Reader> r_;
};

MemoryBus::MemoryBus(QosLibrary qos) : qos_(std::move(qos)) {}

MemoryBus::~MemoryBus() {
  {
    std::lock_guard<std::mutex> lock(mu_);
    stop_ = true;
  }
  if (deadline_thread_.joinable()) deadline_thread_.join();
}

MemoryBus::TopicState& MemoryBus::State(const TopicSpec& topic, const idl::RecordTypeInfo& type) {
  auto it = topics_.find(topic.name);
  if (it == topics_.end()) {
    auto st = std::make_unique<TopicState>();
    st->name = std::string(topic.name);
    st->type = &type;
    st->writer_qos = qos_.Writer(std::string(topic.profile));
    if (st->writer_qos == nullptr) {
      throw Error(qos_.path() + ": no QoS profile '" + std::string(topic.profile) + "' for " + std::string(topic.name));
    }
    it = topics_.emplace(std::string(topic.name), std::move(st)).first;
  }
  if (it->second->type != &type) throw Error("topic " + std::string(topic.name) + " used with two record types");
  return *it->second;
}

std::unique_ptr<RawWriter> MemoryBus::CreateWriter(const TopicSpec& topic, const idl::RecordTypeInfo& type,
                                                   const std::string& partition) {
  std::lock_guard<std::mutex> lock(mu_);
  TopicState& t = State(topic, type);
  ++t.writers;
  return std::make_unique<MemoryWriter>(*this, t, partition);
}

std::unique_ptr<RawReader> MemoryBus::CreateReader(const TopicSpec& topic, const idl::RecordTypeInfo& type,
                                                   RawHandlers handlers) {
  auto r = std::make_shared<Reader>();
  std::vector<std::shared_ptr<void>> replay;
  {
    std::lock_guard<std::mutex> lock(mu_);
    TopicState& t = State(topic, type);
    r->topic = &t;
    r->handlers = std::move(handlers);
    r->qos = qos_.Reader(std::string(topic.profile));
    if (r->qos == nullptr) throw Error(qos_.path() + ": no reader QoS profile '" + std::string(topic.profile) + "'");
    t.readers.push_back(r);
    if (r->qos->durability == QosProfile::Durability::kTransientLocal) {
      const int64_t now = MonotonicNowNs();
      // the writer's history keeps a sample for its own lifespan; the reader takes it only within its own
      int64_t lifespan = t.writer_qos->lifespan ? t.writer_qos->lifespan->count() : INT64_MAX;
      if (r->qos->lifespan) lifespan = std::min<int64_t>(lifespan, r->qos->lifespan->count());
      for (auto& [inst, q] : t.history) {
        // under mu_: Deliver() and CheckDeadlines() (maybe on the deadline thread) use this map too
        if (!q.empty()) r->deadline_start[inst] = now;
        for (auto& k : q) {
          if (!PartitionsMatch(r->handlers.partition, k.partition)) continue;
          if (now - k.written_ns < lifespan) replay.push_back(k.sample);  // expired samples are never delivered
        }
      }
    }
  }
  for (auto& s : replay) {
    if (r->handlers.on_data) r->handlers.on_data(s.get(), SampleInfo{WallNowNs(), type.key_hash(s.get())});
  }
  return std::make_unique<MemoryReader>(*this, r);
}

void MemoryBus::Deliver(TopicState& t, const void* sample, const std::string& partition) {
  const uint64_t inst = t.type->key_hash(sample);
  std::vector<std::shared_ptr<Reader>> readers;
  {
    std::lock_guard<std::mutex> lock(mu_);
    ++t.published;
    if (t.writer_qos->durability == QosProfile::Durability::kTransientLocal) {
      const idl::RecordTypeInfo* type = t.type;
      std::shared_ptr<void> copy(type->create(), [type](void* p) { type->destroy(p); });
      type->copy(sample, copy.get());
      auto& q = t.history[inst];
      q.push_back({std::move(copy), MonotonicNowNs(), partition});
      // keep all: up to the resource limit (nothing in memory is ever unacknowledged, so nothing is refused)
      const int limit = t.writer_qos->max_samples_per_instance > 0 ? t.writer_qos->max_samples_per_instance : 1 << 30;
      const int depth = t.writer_qos->history == QosProfile::History::kKeepLast ? t.writer_qos->depth : limit;
      while (static_cast<int>(q.size()) > depth) q.pop_front();
    }
    for (auto& r : t.readers) {
      if (!PartitionsMatch(r->handlers.partition, partition)) continue;
      r->deadline_start[inst] = MonotonicNowNs();
      readers.push_back(r);
    }
  }
  const SampleInfo info{WallNowNs(), inst};
  for (auto& r : readers) {
    if (r->handlers.on_data) r->handlers.on_data(sample, info);
  }
}

void MemoryBus::Remove(Reader* reader) {
  std::lock_guard<std::mutex> lock(mu_);
  auto& v = reader->topic->readers;
  for (auto it = v.begin(); it != v.end(); ++it) {
    if (it->get() == reader) {
      v.erase(it);
      return;
    }
  }
}

void MemoryBus::CheckDeadlines(int64_t now_ns) {
  std::vector<std::pair<std::shared_ptr<Reader>, uint64_t>> missed;
  {
    std::lock_guard<std::mutex> lock(mu_);
    for (auto& [name, t] : topics_) {
      for (auto& r : t->readers) {
        if (!r->qos->deadline || !r->handlers.on_deadline_missed) continue;
        const int64_t period = r->qos->deadline->count();
        for (auto& [inst, start] : r->deadline_start) {
          if (now_ns - start >= period) {
            start = now_ns;  // like DDS: reported again every further period of silence
            missed.emplace_back(r, inst);
          }
        }
      }
    }
  }
  for (auto& [r, inst] : missed) r->handlers.on_deadline_missed(inst);
}

void MemoryBus::StartDeadlineThread(int period_ms) {
  GC_DEMAND(!deadline_thread_.joinable());
  deadline_thread_ = std::thread([this, period_ms] {
    for (;;) {
      {
        std::lock_guard<std::mutex> lock(mu_);
        if (stop_) return;
      }
      CheckDeadlines(MonotonicNowNs());
      std::this_thread::sleep_for(std::chrono::milliseconds(period_ms));
    }
  });
}

size_t MemoryBus::Published(std::string_view topic) const {
  std::lock_guard<std::mutex> lock(mu_);
  auto it = topics_.find(topic);
  return it == topics_.end() ? 0 : it->second->published;
}

}  // namespace groundcell
