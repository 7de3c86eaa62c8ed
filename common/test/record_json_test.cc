#include <gtest/gtest.h>

#include <functional>
#include <limits>
#include <memory>
#include <set>
#include <string>
#include <vector>

#include "gc_records_fast.hpp"
#include "groundcell/record_json_runtime.hpp"
#include "groundcell/topics.hpp"

namespace groundcell {
namespace {

/** A record of a type known only through the registry, freed with it. */
std::unique_ptr<void, std::function<void(void*)>> Make(const idl::RecordTypeInfo& t) {
  return {t.create(), [&t](void* p) { t.destroy(p); }};
}

TEST(RecordTypes, Registry) {
  const auto& all = idl::AllRecordTypes();
  EXPECT_EQ(all.size(), 20u);
  std::set<std::string> names;
  for (const idl::RecordTypeInfo* t : all) {
    names.insert(t->name);
    EXPECT_EQ(idl::FindRecordType(t->name), t);
    EXPECT_EQ(idl::FindRecordType(t->dds_type_name), t);
    EXPECT_EQ(std::string(t->dds_type_name), std::string("groundcell::") + t->name);
  }
  EXPECT_EQ(names.size(), all.size());
  EXPECT_EQ(idl::FindRecordType("NoSuchRecord"), nullptr);
  EXPECT_EQ(&idl::RecordTypeOf<groundcell::Heartbeat>(), idl::FindRecordType("Heartbeat"));
  // every topic carries a registered record type
  for (const TopicSpec* topic : AllTopics()) {
    EXPECT_NE(idl::FindRecordType(topic->type), nullptr) << topic->name;
  }
}

TEST(RecordJson, EveryTypeRoundTrips) {
  for (const idl::RecordTypeInfo* t : idl::AllRecordTypes()) {
    SCOPED_TRACE(t->name);
    auto a = Make(*t);
    t->fill(a.get(), 7);
    const nlohmann::json j = t->to_json(a.get(), false);
    ASSERT_TRUE(j.is_object());
    auto b = Make(*t);
    ASSERT_NO_THROW(t->from_json(j, b.get())) << j.dump();
    EXPECT_EQ(t->to_json(b.get(), false), j);
    EXPECT_EQ(t->to_json(b.get(), true), t->to_json(a.get(), true));
    EXPECT_EQ(t->key_hash(a.get()), t->key_hash(b.get()));
    // copy gives the same record
    auto c = Make(*t);
    t->copy(a.get(), c.get());
    EXPECT_EQ(t->to_json(c.get(), false), j);
    // the JSON text parses back to the same value (what the ledger and echo print)
    auto d = Make(*t);
    ASSERT_NO_THROW(t->from_json(nlohmann::json::parse(j.dump()), d.get()));
    EXPECT_EQ(t->to_json(d.get(), false), j);
  }
}

/** Every string leaf of `j` that `accept` takes in place of its value gets `s`; every float leaf `x`. */
void Perturb(nlohmann::json& j, const std::string& s, double x, const std::function<bool()>& accept) {
  if (j.is_object() || j.is_array()) {
    for (auto& child : j) Perturb(child, s, x, accept);
    return;
  }
  nlohmann::json before = j;
  if (j.is_string()) {
    j = s;
  } else if (j.is_number_float()) {
    j = x;
  } else {
    return;
  }
  if (!accept()) j = before;
}

// AppendJson writes the very bytes of dump(ToJson(...)): the content hashes, and with them every
// record ID and replay hash, are those of the JSON value, also for escapes, UTF-8 (valid or
// not), NaN, negative zero and floats of every magnitude
TEST(RecordJson, AppendJsonIsTheDumpOfToJson) {
  const std::vector<std::string> strings = {"plain", "a\"b\\c", "tab\there\n", "\x01\x1f\x7f",
                                            "caf\xc3\xa9 \xe2\x82\xac", "bad \xff\xfe", "", "{\"k\":1}"};
  const std::vector<double> floats = {0.1, -0.0, 3.0, 1e-300, 123456789.125, -2.5e17,
                                      std::numeric_limits<double>::quiet_NaN(), 0.30000000000000004};
  size_t compared = 0;
  for (const idl::RecordTypeInfo* t : idl::AllRecordTypes()) {
    SCOPED_TRACE(t->name);
    for (uint64_t seed : {1, 2, 3}) {
      for (size_t k = 0; k < strings.size(); ++k) {
        auto a = Make(*t);
        t->fill(a.get(), seed);
        nlohmann::json j = t->to_json(a.get(), false);
        Perturb(j, strings[k], floats[k], [&] {
          try {
            t->from_json(j, a.get());
            return true;
          } catch (const idl::RecordJsonError&) {
            return false;
          }
        });
        t->from_json(j, a.get());
        for (bool canonical : {false, true}) {
          std::string direct;
          t->append_json(a.get(), canonical, direct);
          EXPECT_EQ(direct, t->to_json(a.get(), canonical).dump(-1, ' ', false, nlohmann::json::error_handler_t::replace))
              << "seed " << seed << " string " << k << (canonical ? " canonical" : "");
          ++compared;
        }
      }
    }
  }
  EXPECT_EQ(compared, idl::AllRecordTypes().size() * 3 * 8 * 2);
}

TEST(RecordJson, AppendJsonContentLeavesOutTheTopLevelIdAndLineageOnly) {
  groundcell::IntentRecord r;
  idl::Fill(r, 4);
  ASSERT_FALSE(r.lineage().empty());
  nlohmann::json j = idl::ToJson(r, true);
  j.erase("id");
  j.erase("lineage");
  std::string direct;
  idl::AppendJson(r, true, direct, /*content=*/true);
  EXPECT_EQ(direct, j.dump(-1, ' ', false, nlohmann::json::error_handler_t::replace));
  EXPECT_NE(direct.find("\"prov\""), std::string::npos);
}

TEST(RecordJson, FillIsDeterministicAndSeedDependent) {
  for (const idl::RecordTypeInfo* t : idl::AllRecordTypes()) {
    SCOPED_TRACE(t->name);
    auto a = Make(*t);
    auto b = Make(*t);
    auto c = Make(*t);
    t->fill(a.get(), 7);
    t->fill(b.get(), 7);
    t->fill(c.get(), 8);
    EXPECT_EQ(t->to_json(a.get(), false), t->to_json(b.get(), false));
    EXPECT_NE(t->to_json(a.get(), false), t->to_json(c.get(), false));
    EXPECT_NE(t->to_json(a.get(), false), t->to_json(Make(*t).get(), false));
  }
}

TEST(RecordJson, CanonicalDropsWallClockFields) {
  groundcell::Heartbeat hb;
  idl::Fill(hb, 7);
  const nlohmann::json full = idl::ToJson(hb);
  const nlohmann::json canon = idl::ToJson(hb, true);
  EXPECT_TRUE(full.contains("sent_wall_ns"));
  EXPECT_TRUE(full.contains("started_wall_ns"));
  EXPECT_FALSE(canon.contains("sent_wall_ns"));
  EXPECT_FALSE(canon.contains("started_wall_ns"));
  EXPECT_EQ(canon.size(), full.size() - 2);
  EXPECT_EQ(canon.at("seq"), full.at("seq"));
  EXPECT_EQ(canon.at("service"), full.at("service"));

  // nested: Provenance.published_wall_ns disappears inside an Instruction
  groundcell::Instruction in;
  idl::Fill(in, 7);
  EXPECT_TRUE(idl::ToJson(in).at("prov").contains("published_wall_ns"));
  EXPECT_FALSE(idl::ToJson(in, true).at("prov").contains("published_wall_ns"));
}

TEST(RecordJson, HeartbeatFields) {
  groundcell::Heartbeat hb;
  hb.service_key(99);
  hb.service("watchdog");
  hb.stage(STAGE_WATCHDOG);
  hb.health(HEALTH_STATE_STOPPING);
  hb.seq(5);
  const nlohmann::json j = idl::ToJson(hb);
  EXPECT_EQ(j.at("service"), "watchdog");
  EXPECT_EQ(j.at("stage"), "watchdog");
  EXPECT_EQ(j.at("health"), "stopping");
  EXPECT_EQ(j.at("seq"), 5);
  EXPECT_EQ(j.at("service_key"), 99);
  EXPECT_EQ(j.at("versions").size(), 10u);
}

/** Valid Heartbeat JSON to break field by field. */
nlohmann::json ValidHeartbeat() {
  groundcell::Heartbeat hb;
  idl::Fill(hb, 7);
  return idl::ToJson(hb);
}

std::string FromJsonError(const nlohmann::json& j) {
  groundcell::Heartbeat hb;
  try {
    idl::FromJson(j, hb);
  } catch (const idl::RecordJsonError& e) {
    return e.what();
  }
  ADD_FAILURE() << "expected RecordJsonError for " << j.dump();
  return "";
}

TEST(RecordJson, FromJsonRejectsUnknownField) {
  nlohmann::json j = ValidHeartbeat();
  j["colour"] = "red";
  EXPECT_EQ(FromJsonError(j), "Heartbeat: unknown field 'colour'");
  j = ValidHeartbeat();
  j["versions"]["extra"] = 1;
  EXPECT_EQ(FromJsonError(j), "Heartbeat.versions: unknown field 'extra'");
}

TEST(RecordJson, FromJsonRejectsMissingField) {
  nlohmann::json j = ValidHeartbeat();
  j.erase("seq");
  EXPECT_EQ(FromJsonError(j), "Heartbeat: missing field 'seq'");
  j = ValidHeartbeat();
  j["versions"].erase("parser");
  EXPECT_EQ(FromJsonError(j), "Heartbeat.versions: missing field 'parser'");
}

TEST(RecordJson, FromJsonRejectsOverBoundString) {
  nlohmann::json j = ValidHeartbeat();
  j["service"] = std::string(40, 'x');
  EXPECT_EQ(FromJsonError(j), "Heartbeat.service: 40 bytes, bound is 32");
  j["service"] = std::string(32, 'x');
  groundcell::Heartbeat hb;
  EXPECT_NO_THROW(idl::FromJson(j, hb));
  EXPECT_EQ(hb.service().to_string(), std::string(32, 'x'));
}

TEST(RecordJson, FromJsonRejectsUnknownEnumValue) {
  nlohmann::json j = ValidHeartbeat();
  j["health"] = "zombie";
  EXPECT_EQ(FromJsonError(j), "Heartbeat.health: unknown value 'zombie'");
  j["health"] = 3;
  EXPECT_EQ(FromJsonError(j), "Heartbeat.health: expected an enumerator name");
}

TEST(RecordJson, FromJsonRejectsWrongTypes) {
  nlohmann::json j = ValidHeartbeat();
  j["seq"] = "five";
  EXPECT_EQ(FromJsonError(j), "Heartbeat.seq: expected an integer");
  j = ValidHeartbeat();
  j["pid"] = -1;
  EXPECT_EQ(FromJsonError(j), "Heartbeat.pid: out of range");
  j = ValidHeartbeat();
  j["pid"] = 4294967296ULL;
  EXPECT_EQ(FromJsonError(j), "Heartbeat.pid: out of range");
  j = ValidHeartbeat();
  j["service"] = 12;
  EXPECT_EQ(FromJsonError(j), "Heartbeat.service: expected a string");
  EXPECT_EQ(FromJsonError(nlohmann::json::array()), "Heartbeat: expected an object");
}

TEST(RecordJson, ArrayBounds) {
  groundcell::BenchRecord b;
  idl::Fill(b, 7);
  nlohmann::json j = idl::ToJson(b);
  j["payload"] = nlohmann::json::array();
  for (int i = 0; i < 65537; ++i) j["payload"].push_back(1);
  groundcell::BenchRecord out;
  try {
    idl::FromJson(j, out);
    FAIL() << "expected RecordJsonError";
  } catch (const idl::RecordJsonError& e) {
    EXPECT_EQ(std::string(e.what()), "BenchRecord.payload: 65537 elements, bound is 65536");
  }
  j["payload"] = {1, 2, 256};
  try {
    idl::FromJson(j, out);
    FAIL() << "expected RecordJsonError";
  } catch (const idl::RecordJsonError& e) {
    EXPECT_EQ(std::string(e.what()), "BenchRecord.payload[2]: out of range");
  }
}

TEST(EnumNames, Reason) {
  const std::vector<std::string> want = {
      "none",          "schema_invalid",        "speaker_unauthorized", "unsupported_request",
      "object_ambiguous", "object_not_found",   "contradiction",        "inconsistent_relation",
      "part_unresolved", "frame_missing",       "unit_missing",         "goal_unobservable",
      "unsat_contract",  "forbidden_request",   "stale_observation",    "occupancy_unknown",
      "precondition_failed", "precondition_unknown", "skill_not_allowed", "unreachable",
      "collision",       "workspace_violation", "contact_not_approved", "not_authorized",
      "approval_denied", "approval_timeout",    "deadline_missed",      "gate_unavailable",
      "overloaded"};
  ASSERT_EQ(idl::kReasonNames.size(), want.size());
  for (size_t i = 0; i < want.size(); ++i) EXPECT_EQ(idl::kReasonNames[i], want[i]) << i;
  EXPECT_EQ(idl::ToString(REASON_UNIT_MISSING), "unit_missing");
  EXPECT_EQ(idl::ToString(REASON_GATE_UNAVAILABLE), "gate_unavailable");
  Reason r = REASON_NONE;
  EXPECT_TRUE(idl::FromString("approval_timeout", r));
  EXPECT_EQ(r, REASON_APPROVAL_TIMEOUT);
  EXPECT_FALSE(idl::FromString("APPROVAL_TIMEOUT", r));
  EXPECT_EQ(r, REASON_APPROVAL_TIMEOUT);
}

TEST(EnumNames, Outcome) {
  const std::vector<std::string> want = {"none", "proposal", "clarify", "inspect", "request_human", "reject"};
  ASSERT_EQ(idl::kOutcomeNames.size(), want.size());
  for (size_t i = 0; i < want.size(); ++i) EXPECT_EQ(idl::kOutcomeNames[i], want[i]) << i;
  EXPECT_EQ(idl::ToString(OUTCOME_REQUEST_HUMAN), "request_human");
  Outcome o = OUTCOME_NONE;
  EXPECT_TRUE(idl::FromString("reject", o));
  EXPECT_EQ(o, OUTCOME_REJECT);
  EXPECT_FALSE(idl::FromString("", o));
  EXPECT_EQ(idl::ToString(static_cast<Outcome>(99)), "invalid");
}

TEST(EnumNames, HealthState) {
  EXPECT_EQ(idl::ToString(HEALTH_STATE_ALIVE), "alive");
  EXPECT_EQ(idl::ToString(HEALTH_STATE_LOST), "lost");
  EXPECT_EQ(idl::ToString(HEALTH_STATE_STOPPED), "stopped");
}

}  // namespace
}  // namespace groundcell
