// Benchmark (not a test): what a gate spends on a record besides its core, in process, per record
// type: CDR serialization and deserialization (what Fast DDS does on each side of a hop), the JSON
// value (idl::ToJson) and its dump, the same bytes written directly (idl::AppendJson), a record's
// lineage content hashes (LineageHashesOf: the two hashes every gate pass carries) and the
// replay hash (CanonicalRecordHash). Baseline: SHA-256 of the record's CDR bytes, in the same run.
//
// Records are the generated filler's (idl::Fill), every string and sequence filled.
//
//   gc-bench-records [--runs N]
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <functional>
#include <string>
#include <vector>

#include <fastdds/dds/topic/TopicDataType.hpp>
#include <fastdds/rtps/common/SerializedPayload.h>

#include "gc_records_fast.hpp"
#include "groundcell/hashing.hpp"
#include "groundcell/signed_lineage.hpp"
#include "pingpong.hpp"

namespace {

using groundcell::bench::StatsJson;
using groundcell::bench::Summarize;

/** Microseconds of each of `runs` calls of f. */
std::vector<double> Time(int runs, const std::function<void()>& f) {
  std::vector<double> us;
  us.reserve(static_cast<size_t>(runs));
  for (int i = 0; i < runs; ++i) {
    const auto t0 = std::chrono::steady_clock::now();
    f();
    us.push_back(std::chrono::duration<double, std::micro>(std::chrono::steady_clock::now() - t0).count());
  }
  return us;
}

template <class T>
std::string Measure(int runs) {
  const groundcell::idl::RecordTypeInfo& info = groundcell::idl::RecordTypeOf<T>();
  T record;
  groundcell::idl::Fill(record, 3);
  std::unique_ptr<eprosima::fastdds::dds::TopicDataType> type(info.make_pubsub_type());
  eprosima::fastrtps::rtps::SerializedPayload_t payload(type->getSerializedSizeProvider(&record)());
  if (!type->serialize(&record, &payload)) return "";
  const std::string cdr(reinterpret_cast<const char*>(payload.data), payload.length);
  std::string json;
  groundcell::idl::AppendJson(record, false, json);
  volatile size_t sink = 0;

  const auto serialize = Time(runs, [&] {
    eprosima::fastrtps::rtps::SerializedPayload_t p(type->getSerializedSizeProvider(&record)());
    type->serialize(&record, &p);
    sink = sink + p.length;
  });
  const auto deserialize = Time(runs, [&] {
    T out;
    eprosima::fastrtps::rtps::SerializedPayload_t p(payload.length);
    std::memcpy(p.data, payload.data, payload.length);
    p.length = payload.length;
    type->deserialize(&p, &out);
  });
  const auto to_json = Time(runs, [&] {
    sink = sink + groundcell::CanonicalDump(groundcell::idl::ToJson(record, true)).size();
  });
  const auto append_json = Time(runs, [&] {
    std::string s;
    groundcell::idl::AppendJson(record, true, s);
    sink = sink + s.size();
  });
  const auto lineage = Time(runs, [&] { sink = sink + groundcell::LineageHashesOf(record).full.size(); });
  const auto replay = Time(runs, [&] { sink = sink + groundcell::CanonicalRecordHash(record).size(); });
  const auto sha_cdr = Time(runs, [&] { sink = sink + groundcell::Sha256Hex(cdr).size(); });

  const double base = Summarize(sha_cdr).p50;
  std::printf("| %s | %zu | %zu | %.1f | %.1f | %.1f | %.1f | %.1f | %.1f | %.1f | %.1f |\n", info.name, cdr.size(),
              json.size(), Summarize(serialize).p50, Summarize(deserialize).p50, Summarize(to_json).p50,
              Summarize(append_json).p50, Summarize(lineage).p50, Summarize(replay).p50, base,
              Summarize(lineage).p50 / base);
  return std::string("\"") + info.name + "\":{\"cdr_bytes\":" + std::to_string(cdr.size()) +
         ",\"json_bytes\":" + std::to_string(json.size()) + ",\"serialize_us\":" + StatsJson(serialize) +
         ",\"deserialize_us\":" + StatsJson(deserialize) + ",\"to_json_dump_us\":" + StatsJson(to_json) +
         ",\"append_json_us\":" + StatsJson(append_json) + ",\"lineage_hashes_us\":" + StatsJson(lineage) +
         ",\"replay_hash_us\":" + StatsJson(replay) + ",\"sha256_of_cdr_us\":" + StatsJson(sha_cdr) + "}";
}

}  // namespace

int main(int argc, char** argv) {
  int runs = 2000;
  for (int i = 1; i < argc; i += 2) {
    if (std::strcmp(argv[i], "--runs") == 0 && i + 1 < argc) {
      runs = std::atoi(argv[i + 1]);
    } else {
      std::fprintf(stderr, "usage: gc-bench-records [--runs N>=100]\n");
      return 2;
    }
  }
  if (runs < 100) {
    std::fprintf(stderr, "gc-bench-records: need --runs >= 100\n");
    return 2;
  }
  std::printf("per record, in process, p50 us of %d calls (records of the generated filler)\n\n", runs);
  std::printf(
      "| record | CDR B | JSON B | serialize | deserialize | ToJson+dump | AppendJson | lineage hashes | replay hash | "
      "SHA-256 of CDR | lineage / SHA-256 of CDR |\n|---|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|\n");
  std::string json;
  json += Measure<groundcell::Instruction>(runs);
  json += "," + Measure<groundcell::ProposerCandidate>(runs);
  json += "," + Measure<groundcell::IntentRecord>(runs);
  json += "," + Measure<groundcell::GroundedTask>(runs);
  json += "," + Measure<groundcell::Proposal>(runs);
  json += "," + Measure<groundcell::Projected>(runs);
  json += "," + Measure<groundcell::GateVerdict>(runs);
  json += "," + Measure<groundcell::SceneSnapshot>(runs);
  std::printf("\n{\"bench\":\"records\",\"runs\":%d,\"records\":{%s}}\n", runs, json.c_str());
  return 0;
}
