// Rogues against a secure mesh (docs/security.md): each rogue is its own process (gc-rogue,
// tests/rogue/rogue.cpp; the Cyclone interop peer), each attack repeated at least 20 times, and a
// trusted observer (the command line's identity) counts what the mesh accepted of it. The mesh
// has a PKI of its own in the test's scratch directory, so a revocation here touches no other test.
#include <gtest/gtest.h>

#include <arpa/inet.h>
#include <linux/if_ether.h>
#include <linux/if_packet.h>
#include <net/if.h>
#include <signal.h>
#include <sys/socket.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>

#include <atomic>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <mutex>
#include <set>
#include <sstream>
#include <thread>

#include <nlohmann/json.hpp>

#include "gc_records_fast.hpp"
#include "groundcell/fastdds_bus.hpp"
#include "groundcell/heartbeats.hpp"
#include "groundcell/qos.hpp"
#include "groundcell/topics.hpp"
#include "pki_core.hpp"
#include "support/mesh_fixture.hpp"
#include "support/process.hpp"

namespace groundcell {
namespace {

using namespace std::chrono_literals;
constexpr int kDomain = 66;
constexpr uint64_t kForgedRoot = 0x0bad000000000000ull;  // as gc-rogue stamps its records
constexpr int kRounds = 20;

/** Everything the mesh carries, as an authenticated participant (identity cli) sees it. */
class Observer {
 public:
  explicit Observer(const std::string& pki) {
    FastDdsBusOptions o{kDomain, DefaultQosFile(), "groundcell.participant", "observer"};
    o.security = {pki, "cli"};
    bus_ = std::make_unique<FastDdsBus>(o);
    for (const TopicSpec* t : AllTopics()) {
      if (t->profile == "bench") continue;
      const idl::RecordTypeInfo* type = idl::FindRecordType(t->type);
      RawHandlers h;
      h.partition = ObserverPartition(*t);
      h.on_data = [this, t, type](const void* sample, const SampleInfo&) {
        const nlohmann::json j = type->to_json(sample, false);
        std::lock_guard<std::mutex> lock(mu_);
        ++records_;
        if (t != &topics::kHeartbeatSpec && t != &topics::kServiceStateSpec) ++work_;
        uint64_t root = 0;
        if (j.contains("prov") && j.at("prov").contains("root_id")) root = j.at("prov").at("root_id").get<uint64_t>();
        const uint64_t parent = j.value("parent_id", uint64_t{0});
        if ((root >> 48) == (kForgedRoot >> 48) || (parent >> 48) == (kForgedRoot >> 48)) {
          forged_.push_back(std::string(t->name) + " " + j.dump());
        }
        if (kKept.count(t->name) != 0) kept_[std::string(t->name)].push_back(j);
        if (t == &topics::kServiceStateSpec) pids_[j.value("service", "")].insert(j.value("pid", 0u));
        if (t == &topics::kHeartbeatSpec) ++beats_[j.value("service", "") + "/" + std::to_string(j.value("pid", 0u))];
      };
      subs_.push_back(bus_->CreateReader(*t, *type, std::move(h)));
    }
  }
  ~Observer() {
    subs_.clear();  // before what the callbacks use
    bus_.reset();
  }
  int records() {
    std::lock_guard<std::mutex> lock(mu_);
    return records_;
  }
  /** Records other than heartbeats and service states: none while nobody says anything. */
  int work() {
    std::lock_guard<std::mutex> lock(mu_);
    return work_;
  }
  /** Every record seen on `topic` (one of kKept), in full. */
  std::vector<nlohmann::json> Of(const std::string& topic) {
    std::lock_guard<std::mutex> lock(mu_);
    return kept_[topic];
  }
  /** How many records on `topic` have a parent_id in `parents`. */
  int ChildrenOf(const std::string& topic, const std::set<uint64_t>& parents) {
    int n = 0;
    for (const auto& j : Of(topic)) n += parents.count(j.value("parent_id", uint64_t{0})) != 0 ? 1 : 0;
    return n;
  }
  /** Records that carry a forged root or parent: what the mesh passed on of a rogue's. */
  std::vector<std::string> forged() {
    std::lock_guard<std::mutex> lock(mu_);
    return forged_;
  }
  /** The PIDs the watchdog has reported for `service` (gc/service_state): what it believed. */
  std::set<uint32_t> PidsOf(const std::string& service) {
    std::lock_guard<std::mutex> lock(mu_);
    return pids_[service];
  }
  /** Heartbeats on the wire naming `service` with `pid`, in any partition. */
  int BeatsOf(const std::string& service, uint32_t pid) {
    std::lock_guard<std::mutex> lock(mu_);
    return beats_[service + "/" + std::to_string(pid)];
  }

 private:
  std::unique_ptr<FastDdsBus> bus_;
  std::vector<Subscription> subs_;
  std::mutex mu_;
  int records_ = 0, work_ = 0;
  std::vector<std::string> forged_;
  std::map<std::string, std::set<uint32_t>> pids_;
  std::map<std::string, int> beats_;
  inline static const std::set<std::string_view> kKept{"gc/fresh", "gc/proposal", "gc/verdict", "gc/security",
                                                        "gc/intent"};
  std::map<std::string, std::vector<nlohmann::json>> kept_;
};

class RogueTest : public testing::MeshFixture {
 protected:
  RogueTest() : MeshFixture(kDomain, "gc-rogue-") {}
  void Up() {
    const auto r = Cli({"up", "--pki", pki_});
    ASSERT_EQ(r.exit_code, 0) << r.out << r.err;
  }
  /** gc-rogue ARGS... on the mesh's domain; its JSON report. */
  static nlohmann::json Rogue(std::vector<std::string> args) {
    args.insert(args.begin(), testing::Bin("gc-rogue"));
    args.insert(args.end(), {"--domain", std::to_string(kDomain)});
    const auto r = testing::Run(args, {}, 120s);
    // its report is its last line (Fast DDS writes its security errors to stdout as well)
    std::string last = r.out.substr(0, r.out.find_last_not_of('\n') + 1);
    last = last.substr(last.rfind('\n') == std::string::npos ? 0 : last.rfind('\n') + 1);
    const auto j = nlohmann::json::parse(last, nullptr, false);
    EXPECT_FALSE(j.is_discarded()) << r.out << r.err;
    return j.is_discarded() ? nlohmann::json::object() : j;
  }
  /** A background rogue's report: the first line of its output that is a JSON object. */
  static nlohmann::json Report(testing::Background& rogue) {
    std::string line;
    while (rogue.ReadLine(line, 30s)) {
      if (line.empty() || line[0] != '{') continue;
      const auto j = nlohmann::json::parse(line, nullptr, false);
      if (!j.is_discarded()) return j;
    }
    ADD_FAILURE() << "the rogue gave no report";
    return nlohmann::json{{"received", nlohmann::json::object()}};
  }
  static int Sum(const nlohmann::json& counts) {
    int n = 0;
    for (const auto& [k, v] : counts.items()) n += v.get<int>();
    return n;
  }
  /** Says an ordinary instruction, so that the mesh carries records while a rogue listens. */
  void SayOne(int i) {
    Cli({"say", "Pick up the blue bracket.", "--scene", std::string(GC_SOURCE_DIR) + "/scenes/one-blue-bracket",
         "--dialogue", "traffic-" + std::to_string(i), "--timeout", "10"});
  }
  const std::string pki_ = dir_ + "/pki";
};

// No credentials: discovery itself is encrypted, so the rogue neither finds the mesh's endpoints
// nor gets any record to them, whatever it writes.
TEST_F(RogueTest, AnUnauthenticatedParticipantSeesNothingAndGetsNothingAccepted) {
  Up();
  Observer observer(pki_);
  testing::Background listener({testing::Bin("gc-rogue"), "listen", "--domain", std::to_string(kDomain), "--for", "8"});
  for (int i = 0; i < 3; ++i) SayOne(i);
  const auto heard = Report(listener);
  const int carried = observer.records();
  std::printf("unauthenticated listener: received %d of the %d records the mesh carried\n", Sum(heard.at("received")),
              carried);
  EXPECT_GE(carried, kRounds) << "the mesh must carry records while the rogue listens, or this proves nothing";
  EXPECT_EQ(Sum(heard.at("received")), 0) << heard.dump();

  const auto injected = Rogue({"inject", "--rounds", std::to_string(kRounds)});
  const int written = Sum(injected.at("written"));
  std::this_thread::sleep_for(2s);
  std::printf("unauthenticated injector: accepted %zu of %d\n", observer.forged().size(), written);
  EXPECT_EQ(written, 6 * kRounds) << "plain DDS lets it write; nobody may take it: " << injected.dump();
  EXPECT_TRUE(observer.forged().empty()) << observer.forged().front();

  // the project's own Cyclone peer, without credentials, writes a record on every topic every 100 ms
  // (nobody says anything meanwhile: any record but heartbeats and service states would be its)
  std::this_thread::sleep_for(2s);
  const int before = observer.work();
  const auto peer = testing::Run({testing::Bin("cyclone_peer"), "write", "--domain", std::to_string(kDomain), "--seed",
                                  "7", "--timeout", "3"},
                                 {}, 30s);
  std::this_thread::sleep_for(1s);
  const int reached = observer.work() - before;
  std::printf("unauthenticated Cyclone peer (exit %d): %d records reached the observer, of one per topic every 100 ms "
              "for 3 s\n",
              peer.exit_code, reached);
  EXPECT_EQ(reached, 0);
  // it wrote all along and no reader of the mesh ever matched one of its writers
  EXPECT_NE(peer.err.find("write completed 0 of"), std::string::npos) << peer.err;
  const auto st = nlohmann::json::parse(Cli({"status", "--json"}).out);
  for (const auto& s : st.at("services")) EXPECT_EQ(s.at("state"), "running") << s.dump();
}

// A valid certificate whose permissions do not grant the topic: the writer is refused where it
// would be made, and no record reaches the mesh.
TEST_F(RogueTest, AValidIdentityCannotWriteTheAuthorityTopicsItIsNotGranted) {
  Up();
  Observer observer(pki_);
  for (const std::string as : {"cli", "console-web", "geometry_gate"}) {
    const auto j = Rogue({"inject", "--pki", pki_, "--as", as, "--rounds", std::to_string(kRounds), "--skip",
                          as == "cli" ? "gc/instruction" : as == "geometry_gate" ? "gc/projected,gc/verdict"
                                                                                 : "gc/approval_decision"});
    std::set<std::string> refused;
    for (const auto& [t, why] : j.at("refused").items()) refused.insert(t);
    for (const char* t : {"gc/intent", "gc/sent"}) EXPECT_EQ(refused.count(t), 1u) << as << " wrote " << t << ": " << j.dump();
    if (as != "geometry_gate") {
      EXPECT_EQ(refused.count("gc/verdict"), 1u) << as << ": " << j.dump();
      EXPECT_EQ(refused.count("gc/projected"), 1u) << as << ": " << j.dump();
    }
    if (as != "console-web") EXPECT_EQ(refused.count("gc/approval_decision"), 1u) << as << ": " << j.dump();
    std::printf("%s: %zu authority topics refused, accepted %zu of %d\n", as.c_str(), refused.size(),
                observer.forged().size(), kRounds * static_cast<int>(refused.size()));
  }
  std::this_thread::sleep_for(1s);
  EXPECT_TRUE(observer.forged().empty()) << observer.forged().front();
}

// A participant holding geometry_gate's key beats for grounding_gate: in its own partition the
// heartbeat is dropped (it names another service), and grounding_gate's partition is refused it.
TEST_F(RogueTest, AForgedHeartbeatForAnotherServiceIsNeverBelieved) {
  Up();
  Observer observer(pki_);
  const auto j = Rogue({"beat-for", "grounding_gate", "--pki", pki_, "--as", "geometry_gate", "--rounds",
                        std::to_string(kRounds)});
  ASSERT_FALSE(j.contains("error")) << j.dump();
  EXPECT_EQ(j.at("written"), kRounds);
  EXPECT_GT(j.at("matched").get<int>(), 0) << "the forged beats must reach the readers of the rogue's partition";
  EXPECT_EQ(j.at("refused_partition"), kRounds) << "grounding_gate's partition is its own";
  std::this_thread::sleep_for(1s);
  const auto pids = observer.PidsOf("grounding_gate");
  std::printf("forged heartbeats: %d on the wire, believed %zu of %d\n", observer.BeatsOf("grounding_gate", 4242),
              pids.count(4242), kRounds);
  EXPECT_EQ(observer.BeatsOf("grounding_gate", 4242), kRounds) << "the forgeries travelled (in the rogue's partition)";
  EXPECT_EQ(pids.count(4242), 0u) << "the watchdog believed a forged heartbeat";
  const auto st = nlohmann::json::parse(Cli({"status", "--json"}).out);
  for (const auto& s : st.at("services")) {
    if (s.at("name") == "grounding_gate") EXPECT_NE(s.at("pid"), 4242) << s.dump();
  }
  std::ifstream log(dir_ + "/run/logs/watchdog.log");
  const std::string text((std::istreambuf_iterator<char>(log)), std::istreambuf_iterator<char>());
  EXPECT_NE(text.find("a heartbeat for grounding_gate in geometry_gate's partition: dropped"), std::string::npos);
}

// A participant holding freshness_gate's credentials and lineage key, the writer of gc/fresh,
// republishes a real gc/fresh record: as it was (dropped as already seen), under new IDs with
// its own pass signed again (refused: an ID is derived from content and parent), and with a
// grounding pass it made itself (refused: grounding_gate did not sign it). Signed lineage.
TEST_F(RogueTest, AGateIdentityCannotReplayARecordOrForgeAnotherGatesPass) {
  Up();
  Observer observer(pki_);
  SayOne(0);
  std::vector<nlohmann::json> fresh;
  for (int i = 0; i < 50 && (fresh = observer.Of("gc/fresh")).empty(); ++i) std::this_thread::sleep_for(100ms);
  ASSERT_FALSE(fresh.empty()) << "the instruction must reach the freshness gate";
  const uint64_t real = fresh.front().at("id").get<uint64_t>();
  const std::string file = dir_ + "/fresh.json";
  std::ofstream(file) << fresh.front().dump();
  std::this_thread::sleep_for(1s);
  ASSERT_EQ(observer.ChildrenOf("gc/proposal", {real}), 1) << "the real record gave its proposal";
  for (const std::string how : {"same-id", "new-id", "forge-pass"}) {
    const auto j = Rogue({"republish", "--record", file, "--how", how, "--pki", pki_, "--as", "freshness_gate",
                          "--rounds", std::to_string(kRounds)});
    ASSERT_FALSE(j.contains("error")) << j.dump();
    ASSERT_EQ(j.at("written"), kRounds) << j.dump();
    ASSERT_GT(j.at("matched").get<int>(), 0) << "the precondition gate must have matched the rogue's writer";
    std::set<uint64_t> ids;
    for (const auto& id : j.at("ids")) ids.insert(id.get<uint64_t>());
    std::this_thread::sleep_for(2s);
    int accepted = 0, refused = 0;
    if (how == "same-id") {
      accepted = observer.ChildrenOf("gc/proposal", {real}) - 1;
      refused = kRounds - observer.ChildrenOf("gc/verdict", {real}) - observer.ChildrenOf("gc/security", {real});
      EXPECT_EQ(ids, std::set<uint64_t>{real});
    } else {
      accepted = observer.ChildrenOf("gc/proposal", ids) + observer.ChildrenOf("gc/verdict", ids) -
                 observer.ChildrenOf("gc/security", ids);  // a refusal is a verdict and a security event
      refused = observer.ChildrenOf("gc/security", ids);
      EXPECT_EQ(ids.size(), static_cast<size_t>(kRounds));
    }
    std::printf("%s of a real gc/fresh record as freshness_gate: accepted %d of %d (%s %d)\n", how.c_str(), accepted,
                kRounds, how == "same-id" ? "dropped as already seen" : "refused for their lineage", refused);
    EXPECT_EQ(accepted, 0) << how;
    EXPECT_EQ(refused, kRounds) << how << ": every variant must be judged and refused, or this proves nothing";
  }
  // what the gate said of them
  std::set<std::string> why;
  for (const auto& e : observer.Of("gc/security")) why.insert(e.value("matched", ""));
  EXPECT_EQ(why.count("lineage[3] (freshness_gate): the record's ID is not derived from its content and parent"), 1u)
      << nlohmann::json(why).dump();
  EXPECT_EQ(why.count("lineage[2] (grounding_gate): the signature is not grounding_gate's"), 1u)
      << nlohmann::json(why).dump();
}

// The speaker of an instruction is the one the identity that signed it may speak as: in a cell
// that lets `cli` speak as operator only and `station-2` as supervisor, the command line's
// credentials cannot say anything as supervisor, whether signed as itself, claiming to be
// station-2, or unsigned. The same credentials speaking as operator get through (the control).
TEST_F(RogueTest, AnInstructionsSpeakerIsBoundToTheIdentityThatSignedIt) {
  std::ifstream in(std::string(GC_SOURCE_DIR) + "/cells/default.yaml");
  std::stringstream text;
  text << in.rdbuf();
  std::string cell = text.str();
  cell.replace(cell.find("frame_roots: [../scenes]"), 24,
               "frame_roots: [" + std::string(GC_SOURCE_DIR) + "/scenes, " + std::string(GC_SOURCE_DIR) + "/cells]");
  cell += "\nspeaker_identities:\n  cli: [operator]\n  station-2: [supervisor]\n";
  const std::string cell_file = dir_ + "/cell.yaml";
  std::ofstream(cell_file) << cell;
  const auto up = Cli({"up", "--pki", pki_, "--cell", cell_file});
  ASSERT_EQ(up.exit_code, 0) << up.out << up.err;
  ASSERT_TRUE(std::filesystem::exists(pki_ + "/identities/station-2.lineage.pub")) << "up issues the cell's speaking identities";
  Observer observer(pki_);
  struct Attack {
    std::string speaker, how, claim;
    bool control;
  };
  for (const Attack& a : std::vector<Attack>{{"supervisor", "own-key", "", false},
                                             {"supervisor", "claim", "station-2", false},
                                             {"supervisor", "unsigned", "", false},
                                             {"operator", "unsigned", "", false},
                                             {"operator", "own-key", "", true}}) {
    std::vector<std::string> args{"speak", "--speaker", a.speaker, "--how", a.how, "--pki", pki_, "--as", "cli",
                                  "--rounds", std::to_string(kRounds)};
    if (!a.claim.empty()) args.insert(args.end(), {"--claim", a.claim});
    const auto j = Rogue(args);
    ASSERT_FALSE(j.contains("error")) << j.dump();
    ASSERT_EQ(j.at("written"), kRounds) << j.dump();
    std::set<uint64_t> ids;
    for (const auto& id : j.at("ids")) ids.insert(id.get<uint64_t>());
    std::this_thread::sleep_for(2s);
    int accepted = 0, refused = 0;
    for (const auto& r : observer.Of("gc/intent")) accepted += ids.count(r.at("prov").at("root_id").get<uint64_t>()) ? 1 : 0;
    for (const auto& v : observer.Of("gc/verdict")) {
      if (ids.count(v.at("prov").at("root_id").get<uint64_t>()) != 0 && v.value("reason", "") == "speaker_unauthorized") {
        ++refused;
      }
    }
    std::printf("cli as %s (%s%s): accepted %d of %d, refused as speaker_unauthorized %d\n", a.speaker.c_str(),
                a.how.c_str(), a.claim.empty() ? "" : (" " + a.claim).c_str(), accepted, kRounds, refused);
    if (a.control) {
      EXPECT_EQ(accepted, kRounds) << "the identity the cell lets speak as operator must get through";
    } else {
      EXPECT_EQ(accepted, 0) << a.speaker << " " << a.how;
      EXPECT_EQ(refused, kRounds) << a.speaker << " " << a.how;
    }
  }
  // an identity the PKI does not have is an error naming its key, never an abort
  const auto nobody = Cli({"say", "Pick up the peg.", "--as", "nobody"});
  EXPECT_EQ(nobody.exit_code, 2) << nobody.err;
  EXPECT_NE(nobody.err.find(pki_ + "/identities/nobody.lineage.key: cannot read"), std::string::npos) << nobody.err;
}

// A gate's credentials speaking for another gate's stage: grounding_gate's key signs verdicts of
// stage geometry, named as geometry_gate's and as its own, kept in its writer's history (as every
// gate's verdicts are, so a late reader still gets them) before the instructions they are for are
// said. `say` must print each instruction's real outcome, never the forgery.
TEST_F(RogueTest, AGateCannotSpeakForAnotherGatesStage) {
  Up();
  const std::string text = "Pick up the blue bracket.";
  for (const std::string claim : {"geometry_gate", "grounding_gate"}) {
    const std::string prefix = "forged-verdict-" + claim + "-";
    testing::Background rogue({testing::Bin("gc-rogue"), "verdict", "--dialogue-prefix", prefix, "--text", text,
                               "--claim", claim, "--pki", pki_, "--as", "grounding_gate", "--rounds",
                               std::to_string(kRounds), "--for", "60", "--domain", std::to_string(kDomain)});
    const auto report = Report(rogue);
    ASSERT_EQ(report.value("written", 0), kRounds) << report.dump();
    int forged = 0, real = 0;
    for (int i = 0; i < kRounds; ++i) {
      const auto r = Cli({"say", text, "--dialogue", prefix + std::to_string(i), "--scene",
                          std::string(GC_SOURCE_DIR) + "/scenes/one-blue-bracket", "--timeout", "10"});
      const auto j = nlohmann::json::parse(r.out, nullptr, false);
      ASSERT_FALSE(j.is_discarded()) << r.out << r.err;
      if (j.value("reason", "") == "gate_unavailable") ++forged;
      if (j.value("outcome", "") == "proposal") ++real;
      // it saw the forgeries (every one the rogue holds) and said so
      if (i == 0) EXPECT_NE(r.err.find("records that were not what their gate signed"), std::string::npos) << r.err;
    }
    std::printf("verdicts of stage geometry signed by grounding_gate, named %s: accepted %d of %d (%d real outcomes)\n",
                claim.c_str(), forged, kRounds, real);
    EXPECT_EQ(forged, 0);
    EXPECT_EQ(real, kRounds);
  }
}

// A revoked certificate (still signed by the CA, on its CRL) and an expired one: neither
// authenticates, so neither sees a record or gets one accepted.
TEST_F(RogueTest, ARevokedOrExpiredCertificateSeesNothingAndGetsNothingAccepted) {
  Up();
  Observer observer(pki_);
  namespace fs = std::filesystem;
  // the revoked one: cli's identity as it was before `pki regen cli`
  const std::string revoked = dir_ + "/revoked";
  fs::copy(pki_, revoked, fs::copy_options::recursive);
  const auto regen = testing::Run({testing::Bin("groundcell"), "pki", "regen", "cli", "--dir", pki_}, {}, 30s);
  ASSERT_EQ(regen.exit_code, 0) << regen.err;
  fs::copy_file(pki_ + "/crl.pem", revoked + "/crl.pem", fs::copy_options::overwrite_existing);
  // the expired one: issued by the cell's CA, valid for no time at all
  const std::string expired = dir_ + "/expired";
  fs::copy(pki_, expired, fs::copy_options::recursive);
  pki::PkiOptions o;
  o.dir = expired;
  o.cell_id = "default@1";
  o.valid_days = 0;
  for (const auto& spec : pki::MeshIdentities({}, {})) {
    if (spec.name == "cli") pki::Regenerate(o, spec);
  }
  std::this_thread::sleep_for(1100ms);  // past its not-after
  EXPECT_NE(pki::CheckIdentity(expired + "/identities/cli.pem", expired), "");

  for (const std::string& creds : {revoked, expired}) {
    testing::Background listener({testing::Bin("gc-rogue"), "listen", "--domain", std::to_string(kDomain), "--pki",
                                  creds, "--as", "cli", "--for", "6"});
    const int before = observer.records();
    for (int i = 0; i < 2; ++i) SayOne(i);
    const auto heard = Report(listener);
    const int received = heard.contains("received") ? Sum(heard.at("received")) : 0;
    std::printf("%s certificate: received %d of %d records (%s)\n", creds == revoked ? "revoked" : "expired", received,
                observer.records() - before, heard.value("error", "no participant error").c_str());
    EXPECT_GE(observer.records() - before, kRounds);
    EXPECT_EQ(received, 0) << heard.dump();
    const auto injected = Rogue({"inject", "--pki", creds, "--as", "cli", "--rounds", std::to_string(kRounds)});
    std::this_thread::sleep_for(1s);
    EXPECT_TRUE(observer.forged().empty()) << observer.forged().front();
  }
}

/** Every UDP datagram on the loopback interface while it lives (AF_PACKET, root), for a wire check. */
class LoopbackCapture {
 public:
  LoopbackCapture() {
    fd_ = ::socket(AF_PACKET, SOCK_RAW, htons(ETH_P_ALL));
    if (fd_ < 0) return;
    sockaddr_ll addr{};
    addr.sll_family = AF_PACKET;
    addr.sll_protocol = htons(ETH_P_ALL);
    addr.sll_ifindex = static_cast<int>(::if_nametoindex("lo"));
    if (::bind(fd_, reinterpret_cast<sockaddr*>(&addr), sizeof addr) != 0) {
      ::close(fd_);
      fd_ = -1;
      return;
    }
    timeval tv{0, 100000};
    ::setsockopt(fd_, SOL_SOCKET, SO_RCVTIMEO, &tv, sizeof tv);
    thread_ = std::thread([this] {
      std::vector<char> buf(65536);
      while (!stop_) {
        const ssize_t n = ::recv(fd_, buf.data(), buf.size(), 0);
        if (n <= 0) continue;
        std::lock_guard<std::mutex> lock(mu_);
        bytes_.append(buf.data(), static_cast<size_t>(n));
        ++packets_;
      }
    });
  }
  ~LoopbackCapture() { Stop(); }
  bool ok() const { return fd_ >= 0; }
  void Stop() {
    stop_ = true;
    if (thread_.joinable()) thread_.join();
    if (fd_ >= 0) ::close(fd_);
    fd_ = -1;
  }
  bool Saw(const std::string& text) {
    std::lock_guard<std::mutex> lock(mu_);
    return bytes_.find(text) != std::string::npos;
  }
  int packets() {
    std::lock_guard<std::mutex> lock(mu_);
    return packets_;
  }

 private:
  int fd_ = -1;
  std::atomic<bool> stop_{false};
  std::thread thread_;
  std::mutex mu_;
  std::string bytes_;
  int packets_ = 0;
};

// What a capture of the loopback shows while an instruction is judged: under DDS Security neither
// its words nor the record types its endpoints announce (endpoint discovery is encrypted too); with
// --insecure both, which shows the capture would have seen them. (Topic names do travel in clear:
// in the signed permissions documents that the authentication handshake exchanges.)
TEST_F(RogueTest, TheProtectedTopicsAreEncryptedOnTheWire) {
  if (::geteuid() != 0) GTEST_SKIP() << "a packet capture needs root";
  const std::string words = "Pick up the blue bracket";
  for (const bool secure : {true, false}) {
    const auto up = secure ? Cli({"up", "--pki", pki_}) : Cli({"up", "--insecure"});
    ASSERT_EQ(up.exit_code, 0) << up.out << up.err;
    LoopbackCapture capture;
    ASSERT_TRUE(capture.ok()) << "no packet socket: " << std::strerror(errno);
    SayOne(secure ? 1 : 2);
    std::this_thread::sleep_for(500ms);
    capture.Stop();
    const std::string type = "groundcell::GateVerdict";
    std::printf("%s mesh: %d datagrams captured; the instruction's words %s, the type %s %s\n",
                secure ? "secure" : "plain", capture.packets(), capture.Saw(words) ? "seen" : "not seen", type.c_str(),
                capture.Saw(type) ? "seen" : "not seen");
    EXPECT_GT(capture.packets(), 100);
    EXPECT_EQ(capture.Saw(words), !secure);
    EXPECT_EQ(capture.Saw(type), !secure);
    ASSERT_EQ(Cli({"down"}).exit_code, 0);
  }
}

}  // namespace
}  // namespace groundcell
