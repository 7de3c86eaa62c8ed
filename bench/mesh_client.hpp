// What the mesh benchmarks share: gate processes started beside the benchmark executable, the
// operator they speak as, paced instruction phases, the serialized size of a record and the
// baseline record (BenchRecord) of a given serialized size.
#pragma once

#include <sys/types.h>

#include <fastdds/rtps/common/SerializedPayload.h>

#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <functional>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "gc_records_fast.hpp"

namespace groundcell::bench {

/** The speaker of the benchmarks' instructions (authorized in cells/default.yaml). */
inline constexpr const char* kSpeaker = "operator";

/**
 * Services as child processes: gc-NAME for each name, found beside this executable, each run as
 * `gc-NAME --domain D --run-dir RUN_DIR --param deployed=NAME,... EXTRA...` with its output in
 * RUN_DIR/NAME.out (GROUNDCELL_BENCH_KEEP=1 keeps RUN_DIR afterwards). Throws if
 * one is not built. Destroying this stops them (SIGTERM), waits for them and removes RUN_DIR.
 */
class ServiceProcesses {
 public:
  ServiceProcesses(const std::vector<std::string>& names, int domain, const std::string& run_dir,
                   const std::vector<std::string>& extra_args = {});
  ~ServiceProcesses();
  ServiceProcesses(const ServiceProcesses&) = delete;
  ServiceProcesses& operator=(const ServiceProcesses&) = delete;

  /** A child that has exited, if any: "NAME (status S, see RUN_DIR/NAME.out)". */
  std::optional<std::string> Dead();

  /** The last `lines` lines of each child's output and JSON log, for an error report (RUN_DIR goes). */
  void PrintOutput(std::FILE* to, size_t lines = 20) const;

 private:
  std::string run_dir_;
  std::vector<std::pair<std::string, pid_t>> children_;
};

/** A paced phase: the instructions it wrote, when it began and ended (groundcell::MonotonicNowNs). */
struct PacedRun {
  std::vector<groundcell::Instruction> instructions;
  int64_t start_ns = 0, end_ns = 0;
  double seconds() const { return static_cast<double>(end_ns - start_ns) / 1e9; }
};

/**
 * `rate` * `seconds` instructions, make(i) each, all made before the first is sent; then send(i,
 * instruction) for each, call i due i / rate s after the first (a late call is not made up for by
 * waiting less later: the ones due follow at once), its prov.published_wall_ns stamped just before.
 */
PacedRun SendPaced(int rate, int seconds, const std::function<groundcell::Instruction(long)>& make,
                   const std::function<void(long, const groundcell::Instruction&)>& send);

/** Serialized size of `record` (encapsulation included); 0 if it does not serialize. */
template <class PubSubType, class T>
size_t SerializedBytes(const T& record) {
  PubSubType type;
  eprosima::fastrtps::rtps::SerializedPayload_t payload(type.m_typeSize);
  if (!type.serialize(const_cast<T*>(&record), &payload)) return 0;
  return payload.length;
}

/** BenchRecord payload length that makes the record serialize to `bytes` (encapsulation included). */
size_t PayloadFor(size_t bytes);

}  // namespace groundcell::bench
