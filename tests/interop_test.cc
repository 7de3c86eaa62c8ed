// The record contract is vendor-neutral: for every topic (so every record type), a sample
// written by a Cyclone DDS C peer is read by a Fast DDS reader, and one written by Fast DDS is
// read by the Cyclone peer, equal field for field to the deterministic expected sample.
#include <gtest/gtest.h>

#include <signal.h>

#include <chrono>
#include <map>
#include <mutex>
#include <set>
#include <thread>

#include "groundcell/fastdds_bus.hpp"
#include "groundcell/qos.hpp"
#include "support/process.hpp"

namespace groundcell {
namespace {

// ctest runs each case as its own process, possibly at the same time: one domain per case.
constexpr int kCycloneToFastDomain = 41;
constexpr int kFastToCycloneDomain = 42;

nlohmann::json Expected(const TopicSpec& t, uint64_t seed) {
  const idl::RecordTypeInfo* type = idl::FindRecordType(t.type);
  void* s = type->create();
  type->fill(s, seed);
  nlohmann::json j = type->to_json(s, false);
  type->destroy(s);
  return j;
}

/** Paths where two JSON values differ, e.g. "prov.versions.cell". */
void Diff(const nlohmann::json& want, const nlohmann::json& got, const std::string& path, std::vector<std::string>& out) {
  if (want.is_number() && got.is_number()) {
    if (want != got) out.push_back(path + " (" + got.dump() + " != " + want.dump() + ")");
  } else if (want.type() != got.type()) {
    out.push_back(path + " (type)");
  } else if (want.is_object()) {
    for (const auto& [k, v] : want.items()) {
      if (!got.contains(k)) {
        out.push_back(path + "." + k + " (missing)");
      } else {
        Diff(v, got.at(k), path + "." + k, out);
      }
    }
  } else if (want.is_array()) {
    if (want.size() != got.size()) {
      out.push_back(path + " (length " + std::to_string(got.size()) + " != " + std::to_string(want.size()) + ")");
    } else {
      for (size_t i = 0; i < want.size(); ++i) Diff(want[i], got[i], path + "[" + std::to_string(i) + "]", out);
    }
  } else if (want != got) {
    out.push_back(path + " (" + got.dump() + " != " + want.dump() + ")");
  }
}

size_t LeafCount(const nlohmann::json& j) {
  if (j.is_object() || j.is_array()) {
    size_t n = 0;
    for (const auto& v : j) n += LeafCount(v);
    return n;
  }
  return 1;
}

TEST(InteropTest, EveryRecordTypeIsCovered) {
  std::set<std::string> covered;
  for (const TopicSpec* t : AllTopics()) covered.insert(std::string(t->type));
  for (const idl::RecordTypeInfo* r : idl::AllRecordTypes()) EXPECT_EQ(covered.count(r->name), 1U) << r->name;
}

TEST(InteropTest, CycloneWriterToFastDdsReader) {
  constexpr uint64_t kSeed = 11;
  FastDdsBus bus({kCycloneToFastDomain, DefaultQosFile(), "groundcell.participant", "interop-fast-reader"});
  std::mutex mu;
  std::map<std::string, nlohmann::json> got;
  std::vector<Subscription> subs;
  for (const TopicSpec* t : AllTopics()) {
    const idl::RecordTypeInfo* type = idl::FindRecordType(t->type);
    RawHandlers h;
    h.on_data = [&, t, type](const void* s, const SampleInfo&) {
      std::lock_guard<std::mutex> lock(mu);
      got.emplace(std::string(t->name), type->to_json(s, false));
    };
    subs.push_back(bus.CreateReader(*t, *type, std::move(h)));
  }
  testing::Background peer({testing::Bin("cyclone_peer"), "write", "--domain", std::to_string(kCycloneToFastDomain), "--seed",
                            std::to_string(kSeed), "--timeout", "30"});
  const auto end = std::chrono::steady_clock::now() + std::chrono::seconds(40);
  for (;;) {
    {
      std::lock_guard<std::mutex> lock(mu);
      if (got.size() == AllTopics().size()) break;
    }
    ASSERT_LT(std::chrono::steady_clock::now(), end) << "Fast DDS received " << got.size() << " of "
                                                     << AllTopics().size() << " topics from Cyclone";
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
  ::kill(peer.pid(), SIGTERM);
  EXPECT_EQ(peer.Wait(std::chrono::seconds(20)), 0);
  std::lock_guard<std::mutex> lock(mu);
  for (const TopicSpec* t : AllTopics()) {
    const nlohmann::json want = Expected(*t, kSeed);
    std::vector<std::string> diffs;
    Diff(want, got.at(std::string(t->name)), std::string(t->type), diffs);
    EXPECT_TRUE(diffs.empty()) << t->name << ": " << ::testing::PrintToString(diffs);
    EXPECT_GT(LeafCount(want), 3U);
  }
}

TEST(InteropTest, FastDdsWriterToCycloneReader) {
  constexpr uint64_t kSeed = 12;
  testing::Background peer({testing::Bin("cyclone_peer"), "read", "--domain", std::to_string(kFastToCycloneDomain), "--seed",
                            std::to_string(kSeed), "--timeout", "30"});
  FastDdsBus bus({kFastToCycloneDomain, DefaultQosFile(), "groundcell.participant", "interop-fast-writer"});
  struct W {
    const TopicSpec* topic;
    const idl::RecordTypeInfo* type;
    std::unique_ptr<RawWriter> writer;
    bool written = false;
  };
  std::vector<W> writers;
  for (const TopicSpec* t : AllTopics()) {
    const idl::RecordTypeInfo* type = idl::FindRecordType(t->type);
    writers.push_back({t, type, bus.CreateWriter(*t, *type)});
  }
  // Write every matched topic each round until the peer has printed it: a volatile Cyclone reader
  // that matches after the first write would otherwise miss it.
  std::map<std::string, nlohmann::json> got;
  const auto end = std::chrono::steady_clock::now() + std::chrono::seconds(30);
  while (got.size() < writers.size() && std::chrono::steady_clock::now() < end) {
    for (W& w : writers) {
      if (got.count(std::string(w.topic->name)) != 0 || w.writer->MatchedReaders() == 0) continue;
      void* s = w.type->create();
      w.type->fill(s, kSeed);
      EXPECT_TRUE(w.writer->Write(s)) << w.topic->name;
      w.type->destroy(s);
      w.written = true;
    }
    std::string line;
    while (peer.ReadLine(line, std::chrono::milliseconds(100))) {
      const nlohmann::json j = nlohmann::json::parse(line);
      got.emplace(j.at("topic").get<std::string>(), j.at("record"));
    }
  }
  EXPECT_EQ(peer.Wait(std::chrono::seconds(20)), 0);
  ASSERT_EQ(got.size(), writers.size());
  for (const TopicSpec* t : AllTopics()) {
    std::vector<std::string> diffs;
    Diff(Expected(*t, kSeed), got.at(std::string(t->name)), std::string(t->type), diffs);
    EXPECT_TRUE(diffs.empty()) << t->name << ": " << ::testing::PrintToString(diffs);
  }
}

}  // namespace
}  // namespace groundcell
