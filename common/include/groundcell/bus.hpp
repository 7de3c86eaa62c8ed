// The bus: how a service publishes and subscribes to records, whatever carries them. FastDdsBus
// carries them over DDS between processes; MemoryBus delivers them in-process for unit tests.
// A service only ever sees this interface.
#pragma once

#include <chrono>
#include <cstdint>
#include <functional>
#include <type_traits>
#include <memory>
#include <string>
#include <string_view>

#include "gc_records_fast.hpp"
#include "groundcell/error.hpp"
#include "groundcell/topics.hpp"

namespace groundcell {

/** What the bus knows about one received sample. */
struct SampleInfo {
  int64_t source_wall_ns = 0;  // writer's timestamp
  uint64_t instance = 0;       // opaque instance identity (same value in deadline reports)
  /**
   * The sample's CDR bytes exactly as they arrived (encapsulation header first), when the reader
   * asked for them (RawHandlers::want_cdr) and the bus carries bytes; empty otherwise (in memory).
   * Valid only during the callback.
   */
  std::string_view cdr;
};

/** Callbacks of a reader; any may be empty. They run on a bus thread. */
struct RawHandlers {
  std::function<void(const void* sample, const SampleInfo&)> on_data;
  std::function<void(uint64_t instance)> on_deadline_missed;
  /**
   * The DDS partition the reader is in: "" the default one; "*" every one. A reader in one
   * partition gets only what writers in that partition write, and DDS Security's permissions can
   * grant a partition to one identity alone (the heartbeats: docs/security.md).
   */
  std::string partition;
  /** Hand on_data each sample's received bytes too (SampleInfo::cdr): the ledger's recording. */
  bool want_cdr = false;
};

class RawWriter {
 public:
  virtual ~RawWriter() = default;
  /** Publishes one sample; false when the transport refused it (logged by the caller). */
  virtual bool Write(const void* sample) = 0;
  virtual int MatchedReaders() const = 0;
  /** Waits until reliable readers acknowledged what was written; false on timeout. */
  virtual bool WaitForAcks(std::chrono::milliseconds timeout) { (void)timeout; return true; }
  /**
   * Publishes one sample as if written at `source_wall_ns` (its DDS source timestamp, which
   * LIFESPAN is judged against): a record that is already late, for tests and replay. Throws
   * Error on a bus that cannot stamp.
   */
  virtual bool WriteStamped(const void* sample, int64_t source_wall_ns);
};

class RawReader {
 public:
  virtual ~RawReader() = default;
  virtual int MatchedWriters() const = 0;
  /**
   * When a writer last matched this reader (wall clock ns). A reliable writer's history reaches
   * a reader that joined late only after the writer's next heartbeat when the first sending raced
   * the match, so records written before that time may still be on their way. 0: never, or a bus
   * that hands a writer's history over at once (in memory).
   */
  virtual int64_t LastWriterMatchWallNs() const = 0;
  /**
   * Samples this reader will never get (DDS SAMPLE_LOST: the writer had removed them from its
   * history before they reached this reader), in all. 0 on a bus that cannot lose (in memory).
   */
  virtual uint64_t SamplesLost() const = 0;
};

/** A typed writer. */
template <class T>
class Writer {
 public:
  Writer() = default;
  explicit Writer(std::unique_ptr<RawWriter> raw) : raw_(std::move(raw)) {}
  bool Write(const T& sample) { return raw_->Write(&sample); }
  bool WriteStamped(const T& sample, int64_t source_wall_ns) { return raw_->WriteStamped(&sample, source_wall_ns); }
  int MatchedReaders() const { return raw_->MatchedReaders(); }
  bool WaitForAcks(std::chrono::milliseconds timeout) { return raw_->WaitForAcks(timeout); }
  bool valid() const { return raw_ != nullptr; }

 private:
  std::unique_ptr<RawWriter> raw_;
};

/** A subscription; destroying it unsubscribes. */
using Subscription = std::unique_ptr<RawReader>;

class Bus {
 public:
  virtual ~Bus() = default;

  /** Type-erased writer for `topic`, whose records are of `type`, in `partition` ("" the default). Throws Error on failure. */
  virtual std::unique_ptr<RawWriter> CreateWriter(const TopicSpec& topic, const idl::RecordTypeInfo& type,
                                                  const std::string& partition = "") = 0;
  /** Type-erased reader. Throws Error on failure. */
  virtual std::unique_ptr<RawReader> CreateReader(const TopicSpec& topic, const idl::RecordTypeInfo& type,
                                                  RawHandlers handlers) = 0;
  /** "fastdds" or "memory". */
  virtual std::string_view Kind() const = 0;

  template <class T>
  Writer<T> Advertise(const Topic<T>& topic, const std::string& partition = "") {
    return Writer<T>(CreateWriter(*topic.spec, CheckedType<T>(*topic.spec), partition));
  }

  template <class T>
  Subscription Subscribe(const Topic<T>& topic, std::type_identity_t<std::function<void(const T&, const SampleInfo&)>> on_data,
                         std::function<void(uint64_t)> on_deadline_missed = {}, const std::string& partition = "") {
    RawHandlers h;
    h.on_data = [f = std::move(on_data)](const void* p, const SampleInfo& i) { f(*static_cast<const T*>(p), i); };
    h.on_deadline_missed = std::move(on_deadline_missed);
    h.partition = partition;
    return CreateReader(*topic.spec, CheckedType<T>(*topic.spec), std::move(h));
  }

 private:
  template <class T>
  static const idl::RecordTypeInfo& CheckedType(const TopicSpec& topic) {
    const idl::RecordTypeInfo& t = idl::RecordTypeOf<T>();
    if (topic.type != t.name) {
      throw Error("topic " + std::string(topic.name) + " carries " + std::string(topic.type) + ", not " + t.name);
    }
    return t;
  }
};

}  // namespace groundcell
