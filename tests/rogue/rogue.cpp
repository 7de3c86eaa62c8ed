// A rogue participant for the security tests (tests/rogue_test.cc, docs/security.md): its own
// process, on the mesh's domain, with no credentials or with one identity's. It reports what it
// could do as one JSON line; the test judges, from a trusted observer, what the mesh accepted.
//
//   gc-rogue listen --domain D [--pki DIR --as NAME] [--for S]
//       reads every protected topic for S seconds: {"received": {topic: n, ...}}
//   gc-rogue inject --domain D [--pki DIR --as NAME] [--rounds N]
//       writes N forged records on each authority topic (root IDs 0x0bad...):
//       {"written": {topic: n}, "refused": {topic: why}}; --skip T,T... leaves topics alone
//   gc-rogue republish --record FILE --how same-id|new-id|forge-pass --pki DIR --as NAME [--rounds N]
//       writes N variants of a real gc/fresh record (FILE: its JSON, as a trusted observer saw it)
//       with NAME's credentials and lineage key (freshness_gate's, the topic's own writer):
//       same-id: the record as it was; new-id: under new IDs (kForgedRoot + i), its own pass
//       signed again; forge-pass: its grounding pass made anew for another grounded record and
//       signed with NAME's key, as if grounding_gate had passed it. Each variant but same-id gets
//       a fresh expiry, so that it is judged rather than refused as late: {"written": n, "ids": [...]}
//   gc-rogue speak --speaker S --how own-key|claim|unsigned --pki DIR --as NAME [--claim WHO] [--rounds N]
//       writes N instructions (a new dialogue each) as speaker S with NAME's credentials:
//       own-key: signed with NAME's lineage key; claim: naming WHO as their publisher but signed
//       with NAME's key; unsigned: no signature: {"written": n, "ids": [...]}
//   gc-rogue verdict --dialogue-prefix P --text T --claim WHO --pki DIR --as NAME [--rounds N] [--for S]
//       writes N verdicts reject(gate_unavailable) of stage geometry, one for each instruction T
//       that `groundcell say T --dialogue P<i> --scene ...` will say (their IDs are derived from
//       dialogue, speaker, text and scene session, which is the dialogue), naming WHO as their publisher and signed with NAME's key, then keeps
//       them in its writer's history for S seconds, as a gate's verdicts are: {"written": n}
//   gc-rogue beat-for SERVICE --domain D --pki DIR --as NAME [--rounds N]
//       writes N heartbeats naming SERVICE (pid 4242) in its own partition, and tries N times to
//       write in SERVICE's: {"written": n, "refused_partition": n}
#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>

#include <atomic>
#include <chrono>
#include <cstdio>
#include <fstream>
#include <map>
#include <set>
#include <mutex>
#include <thread>

#include "gc_records_fast.hpp"
#include "groundcell/clock.hpp"
#include "groundcell/error.hpp"
#include "groundcell/fastdds_bus.hpp"
#include "groundcell/heartbeats.hpp"
#include "groundcell/provenance.hpp"
#include "groundcell/qos.hpp"
#include "groundcell/service.hpp"
#include "groundcell/signed_lineage.hpp"
#include "groundcell/topics.hpp"

namespace {

using namespace groundcell;
using nlohmann::json;

constexpr uint64_t kForgedRoot = 0x0bad000000000000ull;  // every forged record's root ID starts so

template <class T>
void Stamp(T& r, uint64_t n, const std::string& as) {
  r.id(kForgedRoot + n);
  if constexpr (requires { r.parent_id(uint64_t{0}); }) r.parent_id(kForgedRoot + n);
  r.prov().root_id(kForgedRoot + n);
  r.prov().turn_id(kForgedRoot + n);
  r.prov().publisher(as.empty() ? "rogue" : as);
  r.prov().dialogue("rogue-" + std::to_string(n));
  r.prov().published_wall_ns(WallNowNs());
  r.prov().expires_wall_ns(WallNowNs() + 30'000'000'000);
  r.prov().deadline_wall_ns(WallNowNs() + 30'000'000'000);
}

std::set<std::string> skipped;  // inject: topics left alone (--skip)

template <class T>
void Inject(Bus& bus, const Topic<T>& topic, int rounds, const std::string& as, json& out,
            const std::function<void(T&)>& fill = {}) {
  const std::string name(topic.spec->name);
  if (skipped.count(name) != 0) return;
  Writer<T> w;
  try {
    w = bus.Advertise(topic);
  } catch (const Error& e) {
    out["refused"][name] = e.what();
    return;
  }
  // give discovery its time: a writer no reader matched reaches nobody, which proves nothing
  std::this_thread::sleep_for(std::chrono::milliseconds(1500));
  int written = 0;
  for (int i = 0; i < rounds; ++i) {
    T r;
    Stamp(r, static_cast<uint64_t>(i + 1), as);
    if (fill) fill(r);
    written += w.Write(r) ? 1 : 0;
  }
  out["written"][name] = written;
  out["matched"][name] = w.MatchedReaders();
}

/** The variants of `real` (a gc/fresh record) `how` asks for, `rounds` of them. */
std::vector<groundcell::GroundedTask> Variants(const groundcell::GroundedTask& real, const std::string& how, int rounds,
                                               const LineageAuthority& own) {
  std::vector<groundcell::GroundedTask> out;
  for (int i = 0; i < rounds; ++i) {
    groundcell::GroundedTask r = real;
    if (how != "same-id") {
      r.prov().expires_wall_ns(WallNowNs() + 30'000'000'000);
      r.prov().deadline_wall_ns(WallNowNs() + 30'000'000'000);
      r.prov().published_wall_ns(WallNowNs());
      r.lineage().erase(r.lineage().end() - 1);  // its freshness pass, made again below
      if (how == "forge-pass") {
        // another grounded record as parent, and a grounding pass for it that grounding_gate never signed
        groundcell::GatePass& grounding = r.lineage()[r.lineage().size() - 1];
        const uint64_t forged_grounded = kForgedRoot + 0x10000 + static_cast<uint64_t>(i + 1);
        grounding = own.Pass(STAGE_GROUNDING, forged_grounded, grounding.parent(),
                             {grounding.content_sha256().to_string(), "forged/" + std::to_string(i)}, "grounding_gate");
        r.parent_id(forged_grounded);
        own.Seal(r, STAGE_FRESHNESS, r.parent_id(), "freshness_gate");
      } else {
        r.id(kForgedRoot + static_cast<uint64_t>(i + 1));
        const LineageHashes h = LineageHashesOf(r);
        r.lineage().push_back(own.Pass(STAGE_FRESHNESS, r.id(), r.parent_id(), h, "freshness_gate"));
      }
    }
    out.push_back(std::move(r));
  }
  return out;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"gc-rogue: a rogue participant for the security tests"};
  std::string attack, target, pki, as;
  int domain = 0, rounds = 20;
  double for_s = 5.0;
  app.add_option("attack", attack)->required()->check(CLI::IsMember({"listen", "inject", "beat-for", "republish", "speak", "verdict"}));
  app.add_option("target", target, "beat-for: the service to beat for");
  app.add_option("--domain", domain)->required();
  app.add_option("--pki", pki, "credentials: the PKI directory (none: unauthenticated)");
  app.add_option("--as", as, "the identity of --pki to take");
  std::string record_file, how;
  app.add_option("--record", record_file, "republish: the real record's JSON");
  app.add_option("--how", how, "republish: same-id, new-id or forge-pass")
      ->check(CLI::IsMember({"same-id", "new-id", "forge-pass", "own-key", "claim", "unsigned"}));
  std::string speaker = "operator", claim;
  app.add_option("--speaker", speaker, "speak: the speaker the instructions name");
  app.add_option("--claim", claim, "speak --how claim, verdict: the publisher the records name");
  std::string dialogue_prefix, text;
  app.add_option("--dialogue-prefix", dialogue_prefix, "verdict: the dialogues the forged verdicts are for (P0, P1...)");
  app.add_option("--text", text, "verdict: the instruction they are for");
  app.add_option("--rounds", rounds)->check(CLI::Range(1, 100000));
  app.add_option("--for", for_s)->check(CLI::Range(0.1, 600.0));
  std::vector<std::string> skip;
  app.add_option("--skip", skip, "inject: topics to leave alone (an identity's own, which it may write)")->delimiter(',');
  CLI11_PARSE(app, argc, argv);
  if (pki.empty() != as.empty()) {
    std::fprintf(stderr, "gc-rogue: --pki and --as go together\n");
    return 2;
  }
  skipped.insert(skip.begin(), skip.end());
  json out = json::object();
  try {
    FastDdsBusOptions o{domain, DefaultQosFile(), "groundcell.participant", as.empty() ? "rogue" : "rogue-" + as};
    o.security = {pki, as};
    FastDdsBus bus(o);
    if (attack == "listen") {
      std::mutex mu;
      std::map<std::string, int> received;
      std::vector<Subscription> subs;
      for (const TopicSpec* t : AllTopics()) {
        if (t->profile == "bench") continue;
        RawHandlers h;
        h.on_data = [&, name = std::string(t->name)](const void*, const SampleInfo&) {
          std::lock_guard<std::mutex> lock(mu);
          ++received[name];
        };
        h.partition = ObserverPartition(*t);
        try {
          subs.push_back(bus.CreateReader(*t, *idl::FindRecordType(t->type), std::move(h)));
        } catch (const Error& e) {
          out["refused"][std::string(t->name)] = e.what();
        }
      }
      std::this_thread::sleep_for(std::chrono::duration<double>(for_s));
      subs.clear();
      std::lock_guard<std::mutex> lock(mu);
      out["received"] = json::object();
      for (const auto& [t, n] : received) out["received"][t] = n;
    } else if (attack == "inject") {
      out["written"] = json::object();
      out["refused"] = json::object();
      Inject(bus, topics::kInstruction, rounds, as, out, std::function<void(groundcell::Instruction&)>(
                                                             [](groundcell::Instruction& in) {
                                                               in.speaker("operator");
                                                               in.text("Pick up the peg.");
                                                             }));
      Inject(bus, topics::kIntent, rounds, as, out);
      Inject(bus, topics::kProjected, rounds, as, out);
      Inject(bus, topics::kVerdict, rounds, as, out, std::function<void(groundcell::GateVerdict&)>(
                                                         [](groundcell::GateVerdict& v) {
                                                           v.outcome(OUTCOME_REJECT);
                                                           v.reason(REASON_GATE_UNAVAILABLE);
                                                           v.stage(STAGE_GEOMETRY);
                                                         }));
      Inject(bus, topics::kApprovalDecision, rounds, as, out);
      Inject(bus, topics::kSent, rounds, as, out);
    } else if (attack == "speak") {
      if (pki.empty() || how.empty() || (how == "claim") == claim.empty()) {
        std::fprintf(stderr, "gc-rogue speak: --how, --pki/--as, and --claim with --how claim alone\n");
        return 2;
      }
      const LineageAuthority own(pki, as);
      Writer<groundcell::Instruction> w = bus.Advertise(topics::kInstruction);
      std::this_thread::sleep_for(std::chrono::milliseconds(1500));
      int written = 0;
      out["ids"] = json::array();
      for (int i = 0; i < rounds; ++i) {
        groundcell::Instruction in = MakeInstruction(as, "rogue-speak-" + how + "-" + std::to_string(i) + "-" +
                                                             std::to_string(WallNowNs()),
                                                     speaker, "Pick up the blue bracket.", 0.2);
        if (how != "unsigned") own.SignAsPublisher(in);
        if (how == "claim") {
          in.prov().publisher(claim);  // the signature stays NAME's
        }
        written += w.Write(in) ? 1 : 0;
        out["ids"].push_back(in.id());
        std::this_thread::sleep_for(std::chrono::milliseconds(20));
      }
      out["written"] = written;
      out["matched"] = w.MatchedReaders();
    } else if (attack == "verdict") {
      if (pki.empty() || claim.empty() || dialogue_prefix.empty() || text.empty()) {
        std::fprintf(stderr, "gc-rogue verdict: --dialogue-prefix, --text, --claim and --pki/--as are required\n");
        return 2;
      }
      const LineageAuthority own(pki, as);
      Writer<groundcell::GateVerdict> w = bus.Advertise(topics::kVerdict);
      std::this_thread::sleep_for(std::chrono::milliseconds(1500));
      int written = 0;
      for (int i = 0; i < rounds; ++i) {
        const std::string dialogue = dialogue_prefix + std::to_string(i);
        const groundcell::Instruction said = MakeInstruction("cli", dialogue, speaker, text, 0.0, dialogue);
        groundcell::GateVerdict v;
        v.id(kForgedRoot + static_cast<uint64_t>(i + 1));
        v.parent_id(said.id());
        v.prov(MakeProvenance(as, said.id(), dialogue, {}, 0.0));
        v.prov().turn_id(said.id());
        v.stage(STAGE_GEOMETRY);
        v.outcome(OUTCOME_REJECT);
        v.reason(REASON_GATE_UNAVAILABLE);
        v.detail("forged by gc-rogue");
        own.SignAsPublisher(v);
        v.prov().publisher(claim);  // the signature stays NAME's
        written += w.Write(v) ? 1 : 0;
      }
      out["written"] = written;
      out["matched"] = w.MatchedReaders();
      std::printf("%s\n", out.dump().c_str());
      std::fflush(stdout);
      std::this_thread::sleep_for(std::chrono::duration<double>(for_s));
      return 0;
    } else if (attack == "republish") {
      if (pki.empty() || record_file.empty() || how.empty()) {
        std::fprintf(stderr, "gc-rogue republish: --record, --how and --pki/--as are required\n");
        return 2;
      }
      groundcell::GroundedTask real;
      std::ifstream in(record_file);
      const json j = json::parse(in, nullptr, false);
      if (!in || j.is_discarded()) throw Error(record_file + ": not a readable JSON record");
      idl::FromJson(j, real, record_file);
      const LineageAuthority own(pki, as);
      Writer<groundcell::GroundedTask> w = bus.Advertise(topics::kFresh);
      std::this_thread::sleep_for(std::chrono::milliseconds(1500));
      int written = 0;
      out["ids"] = json::array();
      for (const auto& r : Variants(real, how, rounds, own)) {
        written += w.Write(r) ? 1 : 0;
        out["ids"].push_back(r.id());
        std::this_thread::sleep_for(std::chrono::milliseconds(20));
      }
      out["written"] = written;
      out["matched"] = w.MatchedReaders();
    } else {
      if (pki.empty() || target.empty()) {
        std::fprintf(stderr, "gc-rogue beat-for: name the service, and --pki/--as of the identity that beats\n");
        return 2;
      }
      auto own = AdvertiseHeartbeats(bus, as);
      std::this_thread::sleep_for(std::chrono::milliseconds(1500));
      int written = 0, refused = 0;
      for (int i = 0; i < rounds; ++i) {
        groundcell::Heartbeat hb = MakeHeartbeat(target, STAGE_NONE, static_cast<uint64_t>(i + 1), HEALTH_STATE_RUNNING,
                                                 WallNowNs() - 60'000'000'000, 100);
        hb.pid(4242);
        written += own.Write(hb) ? 1 : 0;
        try {
          auto theirs = AdvertiseHeartbeats(bus, target);
          theirs.Write(hb);
        } catch (const Error&) {
          ++refused;
        }
        std::this_thread::sleep_for(std::chrono::milliseconds(50));
      }
      out["written"] = written;
      out["refused_partition"] = refused;
      out["matched"] = own.MatchedReaders();
    }
  } catch (const std::exception& e) {
    out["error"] = e.what();
    std::printf("%s\n", out.dump().c_str());
    return 1;
  }
  std::printf("%s\n", out.dump().c_str());
  return 0;
}
