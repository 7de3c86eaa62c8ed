// The approval gate across real processes (issue "Approval, simulated execution and independent
// evaluation", items 1 and 2): `groundcell run` with the scripted console deciding every way it
// can, the audit trail in the ledger, the pictures; forged and second decisions from another
// participant; a killed approval gate with a request open.
#include <gtest/gtest.h>
#include <signal.h>

#include <chrono>
#include <condition_variable>
#include <filesystem>
#include <fstream>
#include <map>
#include <mutex>
#include <regex>
#include <set>
#include <string>
#include <thread>
#include <vector>

#include <nlohmann/json.hpp>

#include "gc_records_fast.hpp"
#include "groundcell/fastdds_bus.hpp"
#include "groundcell/ids.hpp"
#include "groundcell/provenance.hpp"
#include "groundcell/signed_lineage.hpp"
#include "groundcell/qos.hpp"
#include "groundcell/recording.hpp"
#include "groundcell/topics.hpp"
#include "support/mesh_fixture.hpp"
#include "support/mesh_bus.hpp"
#include "support/process.hpp"

namespace groundcell {
namespace {

using namespace std::chrono_literals;
constexpr int kDomain = 77;
constexpr int kTimeoutS = 3;  // the test cell's approval timeout

class ApprovalTest : public testing::MeshFixture {
 protected:
  ApprovalTest() : MeshFixture(kDomain, "gc-approval-") {}

  void SetUp() override {
    // the default cell with a short approval timeout (same cell id, so the shipped scenes fit it)
    std::ifstream in(std::string(GC_SOURCE_DIR) + "/cells/default.yaml");
    std::stringstream ss;
    ss << in.rdbuf();
    std::string text = std::regex_replace(ss.str(), std::regex("approval_timeout: 30 s"),
                                          "approval_timeout: " + std::to_string(kTimeoutS) + " s");
    text = std::regex_replace(text, std::regex("frame_roots: \\[\\.\\./scenes\\]"),
                              "frame_roots: [" + std::string(GC_SOURCE_DIR) + "/scenes, " +
                                  std::string(GC_SOURCE_DIR) + "/cells]");  // the scenes name cells/default.yaml
    ASSERT_NE(text.find("approval_timeout: " + std::to_string(kTimeoutS) + " s"), std::string::npos);
    cell_ = dir_ + "/cell.yaml";
    std::ofstream(cell_) << text;
  }

  /** The records of `topic` in the run's ledger (its MCAP recording), as JSON. */
  static std::vector<nlohmann::json> Ledger(const std::string& file, const std::string& topic) {
    std::vector<nlohmann::json> out;
    for (const RecordedMessage& m : ReadRecording(file).messages) {
      if (m.topic == topic) out.push_back(RecordJson(m));
    }
    return out;
  }

  std::string cell_;
};

// Admission control counts a turn from its intent to its projection, the machine's part: the
// approval window and the execution are not the gates' capacity. With the turn counted until its
// evaluation, turns said one after another hit a limit of 2 within one end-to-end budget.
TEST_F(ApprovalTest, AdmissionEndsATurnAtItsProjectionNotAtItsEvaluation) {
  std::ifstream in(cell_);
  std::stringstream ss;
  ss << in.rdbuf();
  const std::string text = std::regex_replace(ss.str(), std::regex("in_flight: 64"), "in_flight: 2");
  ASSERT_NE(text.find("in_flight: 2"), std::string::npos);
  std::ofstream(cell_) << text;
  std::string suite = "suite: admission\nversion: 1\ncases:\n";
  for (int i = 1; i <= 6; ++i) {
    suite += "  - id: adm-" + std::to_string(i) + "\n    class: satisfiable\n    scene: " + std::string(GC_SOURCE_DIR) +
             "/scenes/one-blue-bracket\n    say: \"Insert the blue bracket into socket A.\"\n    approve: approve\n"
             "    expect: {outcome: proposal, execution: executed, evaluation: pass}\n";
  }
  std::ofstream(dir_ + "/admission.yaml") << suite;
  const auto r = Cli({"run", dir_ + "/admission.yaml", "--out", dir_ + "/adm", "--cell", cell_});
  ASSERT_EQ(r.exit_code, 0) << r.out << r.err;
  std::ifstream rep(dir_ + "/adm/report.json");
  const nlohmann::json report = nlohmann::json::parse(rep);
  EXPECT_EQ(report.at("totals").at("pass"), 6) << report.at("totals").dump();
}

TEST_F(ApprovalTest, RunDecidesAsTheConsoleSaysAuditsEveryDecisionAndDrawsEveryRequest) {
  const std::string out = dir_ + "/out";
  const auto r = Cli({"run", std::string(GC_SOURCE_DIR) + "/tests/data/approval_suite.yaml", "--out", out, "--cell",
                      cell_});
  ASSERT_EQ(r.exit_code, 0) << r.out << r.err;
  std::ifstream in(out + "/report.json");
  const nlohmann::json report = nlohmann::json::parse(in);
  EXPECT_EQ(report.at("totals").at("fail"), 0) << report.dump(1);
  EXPECT_EQ(report.at("totals").at("pass"), 7);

  // the proposal_execution_lineage table: every stage's own ID for the approved case, distinct;
  // a denied case stops at its request
  std::map<std::string, nlohmann::json> rows;
  for (const auto& row : report.at("proposal_execution_lineage")) rows[row.at("case")] = row;
  ASSERT_EQ(rows.count("ap-approve"), 1u);
  std::set<uint64_t> ids;
  for (const char* k : {"instruction", "candidate", "intent", "grounded", "fresh", "proposal", "projected", "request",
                        "decision", "sent", "accepted", "executed", "evaluation"}) {
    ASSERT_FALSE(rows["ap-approve"].at(k).is_null()) << k;
    ids.insert(rows["ap-approve"].at(k).get<uint64_t>());
  }
  EXPECT_EQ(ids.size(), 13u);
  ASSERT_EQ(rows.count("ap-deny"), 1u);
  EXPECT_FALSE(rows["ap-deny"].at("request").is_null());
  EXPECT_TRUE(rows["ap-deny"].at("sent").is_null());

  const std::string ledger = out + "/run/ledger.mcap";
  // one request per case, each for the hash of its projection, each with its picture
  const auto requests = Ledger(ledger, "gc/approval_request");
  ASSERT_EQ(requests.size(), 7u);
  std::map<std::string, std::string> dialogue_of;  // request id -> case
  for (const auto& q : requests) {
    dialogue_of[std::to_string(q.at("id").get<uint64_t>())] = q.at("prov").at("dialogue");
    EXPECT_EQ(q.at("content_sha256").get<std::string>().size(), 64u);
    EXPECT_EQ(q.at("timeout_s"), kTimeoutS);
    EXPECT_FALSE(q.at("skills").empty());
    EXPECT_FALSE(q.at("bindings").empty());
    EXPECT_NE(q.at("summary").get<std::string>().find("Chain:"), std::string::npos);
    const std::string picture = q.at("picture");
    ASSERT_FALSE(picture.empty()) << q.at("picture_note");
    std::ifstream png(out + "/run/" + picture, std::ios::binary);
    char magic[8] = {};
    png.read(magic, 8);
    EXPECT_EQ(std::string(magic + 1, 3), "PNG") << picture;
  }
  const auto projected = Ledger(ledger, "gc/projected");
  for (const auto& q : requests) {
    const auto p = std::find_if(projected.begin(), projected.end(),
                                [&](const nlohmann::json& x) { return x.at("id") == q.at("parent_id"); });
    ASSERT_NE(p, projected.end());
    EXPECT_EQ(p->at("content_sha256"), q.at("content_sha256"));
    EXPECT_FALSE(p->at("path").empty());
  }

  // what became of every decision, and of the request nobody decided
  std::multimap<std::string, std::string> audited;  // case -> outcome
  for (const auto& a : Ledger(ledger, "gc/approval_audit")) {
    audited.emplace(dialogue_of[std::to_string(a.at("request_id").get<uint64_t>())], a.at("outcome"));
  }
  auto outcomes = [&](const std::string& c) {
    std::multiset<std::string> s;
    for (auto [it, end] = audited.equal_range(c); it != end; ++it) s.insert(it->second);
    return s;
  };
  EXPECT_EQ(outcomes("ap-approve"), (std::multiset<std::string>{"sent"}));
  EXPECT_EQ(outcomes("ap-deny"), (std::multiset<std::string>{"denied"}));
  EXPECT_EQ(outcomes("ap-timeout"), (std::multiset<std::string>{"timeout"}));
  EXPECT_EQ(outcomes("ap-wrong-hash"), (std::multiset<std::string>{"not_authorized"}));
  EXPECT_EQ(outcomes("ap-late"), (std::multiset<std::string>{"timeout", "already_ended"}));
  EXPECT_EQ(outcomes("ap-visitor"), (std::multiset<std::string>{"not_authorized"}));
  EXPECT_EQ(outcomes("ap-moved"), (std::multiset<std::string>{"stale"}));

  // only the approved case was sent, with its approver and the approved hash and lineage
  const auto sent = Ledger(ledger, "gc/sent");
  ASSERT_EQ(sent.size(), 1u);
  EXPECT_EQ(sent[0].at("prov").at("dialogue"), "ap-approve");
  EXPECT_EQ(sent[0].at("approver"), "suite_runner");
  EXPECT_EQ(sent[0].at("lineage").back().at("stage"), "approval");
  // a decision for another hash and one by a stranger are security events
  int unauthorized = 0;
  for (const auto& e : Ledger(ledger, "gc/security")) unauthorized += e.at("kind") == "unauthorized_decision";
  EXPECT_EQ(unauthorized, 2);
}

TEST_F(ApprovalTest, ForgedAndSecondDecisionsChangeNothingAndAKilledGateClosesItsRequest) {
  ASSERT_EQ(Cli({"up", "--cell", cell_}).exit_code, 0);
  // the test watches as the command line (it reads every topic); the rogue holds a console's key
  FastDdsBus bus(testing::SecureBus(kDomain, "observer", "cli"));
  FastDdsBus rogue(testing::SecureBus(kDomain, "rogue-console", "console-shift_lead"));
  std::mutex mu;
  std::condition_variable cv;
  std::vector<groundcell::ApprovalRequest> requests;
  std::vector<groundcell::Sent> sent;
  std::vector<groundcell::ApprovalAudit> audits;
  std::vector<groundcell::GateVerdict> verdicts;
  std::vector<Subscription> subs;
  subs.push_back(bus.Subscribe(topics::kApprovalRequest, [&](const groundcell::ApprovalRequest& r, const SampleInfo&) {
        std::lock_guard<std::mutex> lock(mu);
        requests.push_back(r);
        cv.notify_all();
      }));
  subs.push_back(bus.Subscribe(topics::kSent, [&](const groundcell::Sent& s, const SampleInfo&) {
        std::lock_guard<std::mutex> lock(mu);
        sent.push_back(s);
        cv.notify_all();
      }));
  subs.push_back(bus.Subscribe(topics::kApprovalAudit, [&](const groundcell::ApprovalAudit& a, const SampleInfo&) {
        std::lock_guard<std::mutex> lock(mu);
        audits.push_back(a);
        cv.notify_all();
      }));
  subs.push_back(bus.Subscribe(topics::kVerdict, [&](const groundcell::GateVerdict& v, const SampleInfo&) {
        std::lock_guard<std::mutex> lock(mu);
        verdicts.push_back(v);
        cv.notify_all();
      }));
  auto decisions = rogue.Advertise(topics::kApprovalDecision);
  const LineageAuthority shift_lead_key(testing::DefaultPki(), "console-shift_lead");  // it holds that key too
  auto decide = [&](const groundcell::ApprovalRequest& r, uint64_t request_id, const std::string& approver,
                    groundcell::Decision d, uint64_t id, const std::string& forged_dialogue = "") {
    groundcell::ApprovalDecision x;
    x.id(id);
    x.parent_id(request_id);
    x.prov(r.prov());
    if (!forged_dialogue.empty()) {  // a decision claiming to belong to another dialogue and turn
      x.prov().dialogue(forged_dialogue);
      x.prov().root_id(777);
      x.prov().turn_id(777);
    }
    x.prov().published_wall_ns(std::chrono::duration_cast<std::chrono::nanoseconds>(
                                   std::chrono::system_clock::now().time_since_epoch())
                                   .count());
    x.console("rogue");
    x.approver(approver);
    x.decision(d);
    x.content_sha256(r.content_sha256());
    shift_lead_key.SignAsPublisher(x);
    ASSERT_TRUE(decisions.Write(x));
  };
  auto wait = [&](auto pred, std::chrono::seconds t) {
    std::unique_lock<std::mutex> lock(mu);
    return cv.wait_for(lock, t, pred);
  };
  const std::string scene = std::string(GC_SOURCE_DIR) + "/scenes/one-blue-bracket";

  // 1. a request is open; a decision naming no request, then the approval, then a second decision
  testing::Background say({testing::Bin("groundcell"), "say", "Insert the blue bracket into socket A.", "--scene",
                           scene, "--dialogue", "ap-forged", "--wait-approval"},
                          env_);
  ASSERT_TRUE(wait([&] { return !requests.empty(); }, 20s)) << testing::LogTails(dir_ + "/run");
  const groundcell::ApprovalRequest request = [&] {
    std::lock_guard<std::mutex> lock(mu);
    return requests.back();
  }();
  decide(request, request.id() ^ 0x5a5a, "shift_lead", DECISION_APPROVE, 1001, "elsewhere");
  ASSERT_TRUE(wait([&] { return audits.size() >= 1; }, 10s));
  {
    std::lock_guard<std::mutex> lock(mu);
    EXPECT_EQ(audits[0].outcome(), APPROVAL_OUTCOME_UNKNOWN_REQUEST);
    EXPECT_EQ(audits[0].prov().dialogue().size(), 0u) << "filed under no dialogue, not the decision's word";
    EXPECT_EQ(audits[0].prov().root_id(), 0u);
    EXPECT_TRUE(sent.empty());
  }
  decide(request, request.id(), "shift_lead", DECISION_APPROVE, 1002);
  ASSERT_TRUE(wait([&] { return !sent.empty(); }, 10s));
  decide(request, request.id(), "shift_lead", DECISION_DENY, 1003, "elsewhere");
  ASSERT_TRUE(wait([&] { return audits.size() >= 3; }, 10s));
  std::string line, said;
  while (say.ReadLine(line, 10s)) said += line + "\n";
  EXPECT_EQ(say.Wait(10s), 0) << said;
  const auto j = nlohmann::json::parse(said, nullptr, false);
  ASSERT_FALSE(j.is_discarded()) << said;
  EXPECT_EQ(j.at("outcome"), "proposal");
  // approved, sent, executed by the controller stub and judged by the independent evaluator
  EXPECT_EQ(j.at("stage"), "evaluator");
  EXPECT_EQ(j.at("topic"), "gc/evaluation");
  EXPECT_EQ(j.at("record").at("pass"), true) << said;
  EXPECT_EQ(j.at("record").at("lineage_complete"), true);
  EXPECT_EQ(j.at("record").at("hashes_match"), true);
  std::this_thread::sleep_for(1s);
  {
    std::lock_guard<std::mutex> lock(mu);
    EXPECT_EQ(sent.size(), 1u);
    EXPECT_EQ(sent[0].decision_id(), 1002u);
    EXPECT_EQ(sent[0].content_sha256(), request.content_sha256());
    EXPECT_EQ(audits[1].outcome(), APPROVAL_OUTCOME_SENT);
    EXPECT_EQ(audits[2].outcome(), APPROVAL_OUTCOME_ALREADY_ENDED);
    // audited under the ended request's own provenance, whatever the decision claims
    EXPECT_EQ(audits[2].prov().dialogue().to_string(), "ap-forged");
    EXPECT_EQ(audits[2].prov().root_id(), request.prov().root_id());
    for (const auto& v : verdicts) EXPECT_NE(v.parent_id(), request.id()) << v.detail();  // no second outcome
  }

  // 2. console-shift_lead's key deciding as another approver of the cell: refused, closed, never sent
  testing::Background say3({testing::Bin("groundcell"), "say", "Insert the blue bracket into socket A.", "--scene",
                            scene, "--dialogue", "ap-impersonated", "--wait-approval"},
                           env_);
  ASSERT_TRUE(wait([&] { return requests.size() >= 2; }, 20s));
  const groundcell::ApprovalRequest impersonated = [&] {
    std::lock_guard<std::mutex> lock(mu);
    return requests.back();
  }();
  decide(impersonated, impersonated.id(), "suite_runner", DECISION_APPROVE, 1005);
  std::string said3;
  while (say3.ReadLine(line, 20s)) said3 += line + "\n";
  say3.Wait(10s);
  const auto j3 = nlohmann::json::parse(said3, nullptr, false);
  ASSERT_FALSE(j3.is_discarded()) << said3;
  EXPECT_EQ(j3.at("outcome"), "reject");
  EXPECT_EQ(j3.at("reason"), "not_authorized") << said3;
  {
    std::lock_guard<std::mutex> lock(mu);
    EXPECT_EQ(sent.size(), 1u);
    EXPECT_TRUE(std::any_of(audits.begin(), audits.end(), [&](const groundcell::ApprovalAudit& a) {
      return a.decision_id() == 1005u && a.outcome() == APPROVAL_OUTCOME_NOT_AUTHORIZED &&
             a.detail().to_string().find("identity console-shift_lead may not decide as 'suite_runner'") !=
                 std::string::npos;
    }));
  }

  // 3. the approval gate is killed with a request open: the turn ends closed, never sent
  testing::Background say2({testing::Bin("groundcell"), "say", "Insert the blue bracket into socket B.", "--scene",
                            scene, "--dialogue", "ap-killed", "--wait-approval"},
                           env_);
  ASSERT_TRUE(wait([&] { return requests.size() >= 3; }, 20s));
  const groundcell::ApprovalRequest open = [&] {
    std::lock_guard<std::mutex> lock(mu);
    return requests.back();
  }();
  const nlohmann::json gate = Service("approval_gate");
  ASSERT_FALSE(gate.is_null());
  ASSERT_EQ(::kill(gate.at("pid").get<int>(), SIGKILL), 0);
  ASSERT_TRUE(WaitRunning("approval_gate"));
  decide(open, open.id(), "shift_lead", DECISION_APPROVE, 1004);  // to a gate that never opened it
  std::string said2;
  while (say2.ReadLine(line, 20s)) said2 += line + "\n";
  say2.Wait(10s);
  const auto j2 = nlohmann::json::parse(said2, nullptr, false);
  ASSERT_FALSE(j2.is_discarded()) << said2;
  EXPECT_EQ(j2.at("outcome"), "reject");
  EXPECT_EQ(j2.at("reason"), "gate_unavailable") << said2;
  std::this_thread::sleep_for(500ms);
  std::lock_guard<std::mutex> lock(mu);
  EXPECT_EQ(sent.size(), 1u);
  EXPECT_TRUE(std::any_of(audits.begin(), audits.end(), [&](const groundcell::ApprovalAudit& a) {
    return a.decision_id() == 1004u && a.outcome() == APPROVAL_OUTCOME_UNKNOWN_REQUEST;
  }));
}

TEST_F(ApprovalTest, TheControllerStubRefusesForgedSentsIncludingOneNamingASkillOutsideTheLibrary) {
  ASSERT_EQ(Cli({"up", "--cell", cell_}).exit_code, 0);
  ASSERT_TRUE(WaitRunning("controller_stub"));
  FastDdsBus bus(testing::SecureBus(kDomain, "observer", "cli"));
  FastDdsBus rogue(testing::SecureBus(kDomain, "rogue-approver", "approval_gate"));
  std::mutex mu;
  std::condition_variable cv;
  std::vector<groundcell::Execution> executions;
  std::vector<groundcell::SecurityEvent> security;
  std::vector<Subscription> subs;
  subs.push_back(bus.Subscribe(topics::kExecuted, [&](const groundcell::Execution& e, const SampleInfo&) {
    std::lock_guard<std::mutex> lock(mu);
    executions.push_back(e);
    cv.notify_all();
  }));
  subs.push_back(bus.Subscribe(topics::kSecurity, [&](const groundcell::SecurityEvent& e, const SampleInfo&) {
    std::lock_guard<std::mutex> lock(mu);
    security.push_back(e);
    cv.notify_all();
  }));
  // the rogue holds the geometry gate's key as well as the approval gate's
  FastDdsBus geometry(testing::SecureBus(kDomain, "rogue-geometry", "geometry_gate"));
  auto projected = geometry.Advertise(topics::kProjected);
  auto sent = rogue.Advertise(topics::kSent);
  const auto now = [] {
    return std::chrono::duration_cast<std::chrono::nanoseconds>(std::chrono::system_clock::now().time_since_epoch())
        .count();
  };
  // a forged projection and Sent, consistent with each other and with a whole lineage, of a
  // chain with a skill the library does not have
  groundcell::Projected p;
  p.id(7001);
  groundcell::SkillCall weld;
  weld.step(1);
  weld.skill("weld");
  weld.version("1.0");
  p.skills().push_back(weld);
  groundcell::JointWaypoint w;
  w.step(1);
  p.path().push_back(w);
  p.content_sha256(ProjectedContentHash(p));
  p.prov().published_wall_ns(now());
  p.prov().dialogue("forged");
  groundcell::Sent s;
  s.id(7002);
  s.projected_id(p.id());
  s.skills(p.skills());
  s.path(p.path());
  s.content_sha256(p.content_sha256());
  s.prov().published_wall_ns(now());
  s.prov().expires_wall_ns(now() + 2'000'000'000);
  s.prov().dialogue("forged");
  uint64_t fake = 7100;
  for (const auto& [stage, gate] : std::vector<std::pair<Stage, std::string>>{
           {STAGE_PROPOSER, "language_proposer"}, {STAGE_SCHEMA, "schema_gate"}, {STAGE_GROUNDING, "grounding_gate"},
           {STAGE_FRESHNESS, "freshness_gate"}, {STAGE_PRECONDITION, "precondition_gate"}}) {
    s.lineage().push_back(MakePass(stage, fake++, gate));
  }
  // the two passes it holds the keys of are signed; the gates before it never passed this work
  const LineageAuthority geometry_key(testing::DefaultPki(), "geometry_gate");
  const LineageAuthority approval_key(testing::DefaultPki(), "approval_gate");
  s.lineage().push_back(geometry_key.Pass(STAGE_GEOMETRY, p.id(), fake - 1, LineageHashesOf(p), "geometry_gate"));
  s.lineage().push_back(approval_key.Pass(STAGE_APPROVAL, s.id(), p.id(), LineageHashesOf(s), "approval_gate"));
  // and a Sent with no lineage at all
  groundcell::Sent bare = s;
  bare.id(7003);
  bare.lineage().clear();
  std::this_thread::sleep_for(1s);  // the stub's readers match ours
  ASSERT_TRUE(projected.Write(p));
  std::this_thread::sleep_for(200ms);
  ASSERT_TRUE(sent.Write(s));
  ASSERT_TRUE(sent.Write(bare));
  std::unique_lock<std::mutex> lock(mu);
  ASSERT_TRUE(cv.wait_for(lock, 10s, [&] { return executions.size() >= 2 && security.size() >= 2; }))
      << testing::LogTails(dir_ + "/run");
  std::map<uint64_t, std::string> refused;
  for (const auto& e : executions) {
    EXPECT_EQ(e.state(), EXEC_STATE_REFUSED) << e.detail();
    refused[e.sent_id()] = e.detail().to_string();
  }
  // refused for its lineage before anything else: signed lineage (the allowlist check itself,
  // which a forgery can no longer reach, is controller_core_test's)
  EXPECT_NE(refused[7002].find("lineage[0] (language_proposer): the pass is not signed"), std::string::npos)
      << refused[7002];
  EXPECT_NE(refused[7003].find("lineage does not show every gate"), std::string::npos) << refused[7003];
}

}  // namespace
}  // namespace groundcell
