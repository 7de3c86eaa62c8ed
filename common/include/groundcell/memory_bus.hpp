// In-process bus for unit tests: synchronous delivery in the publisher's thread, QoS taken from
// the same profile file as DDS (transient-local history for late joiners, per-instance deadline).
#pragma once

#include <map>
#include <memory>
#include <mutex>
#include <thread>
#include <vector>

#include "groundcell/bus.hpp"
#include "groundcell/qos.hpp"

namespace groundcell {

class MemoryBus : public Bus {
 public:
  /** `qos` gives each topic's profile; deadlines are checked by CheckDeadlines(). */
  explicit MemoryBus(QosLibrary qos);
  ~MemoryBus() override;

  std::unique_ptr<RawWriter> CreateWriter(const TopicSpec& topic, const idl::RecordTypeInfo& type,
                                          const std::string& partition = "") override;
  std::unique_ptr<RawReader> CreateReader(const TopicSpec& topic, const idl::RecordTypeInfo& type,
                                          RawHandlers handlers) override;
  std::string_view Kind() const override { return "memory"; }

  /** Reports every instance whose reader deadline has passed at monotonic time `now_ns`. */
  void CheckDeadlines(int64_t now_ns);
  /** Runs CheckDeadlines every `period_ms` on a background thread until destroyed. */
  void StartDeadlineThread(int period_ms);
  /** Number of records written on a topic so far. */
  size_t Published(std::string_view topic) const;

  struct Reader;
  struct TopicState;

 private:
  friend class MemoryWriter;
  friend class MemoryReader;
  void Deliver(TopicState& topic, const void* sample, const std::string& partition);
  void Remove(Reader* reader);
  TopicState& State(const TopicSpec& topic, const idl::RecordTypeInfo& type);

  QosLibrary qos_;
  mutable std::mutex mu_;
  std::map<std::string, std::unique_ptr<TopicState>, std::less<>> topics_;
  std::thread deadline_thread_;
  bool stop_ = false;
};

}  // namespace groundcell
