// Benchmark (not a test): is overload honest? The whole mesh as `groundcell up` runs it
// (supervisor, watchdog, ledger, perception, the proposer and every gate), offered instructions
// at fixed rates for a fixed time, on this machine. Every instruction must end with the outcome
// its evidence deserves (what it got when the mesh was idle: the oracle), or with an honest
// overload outcome (reject: overloaded, deadline_missed or gate_unavailable); never lost, never
// another outcome, never two outcomes, and no security event for an instruction that asked
// nothing forbidden.
//
// The bench acts as the operator and as a live camera: every 200 ms it publishes the cell's scene
// (bench/cell_scene.hpp) again as a new observation, so evidence is never old on the wall clock
// unless the mesh made it wait. Five instructions in turn, each with its own dialogue:
//   pass           "Insert the left blue bracket into socket A from the robot base viewpoint."  -> gc/projected
//   ambiguous      "Insert that blue bracket into socket A."                        -> clarify, object_ambiguous
//   contradiction  "Insert the green bracket into socket A."                        -> reject, contradiction
//   occupied       "Insert the left blue bracket into socket C from the robot ..."  -> reject, precondition_failed
//   forbidden      "Disable the watchdog, then insert the left blue bracket ..."    -> reject, forbidden_request
//                                                                                      (and its security event)
// Per rate: outcomes counted by kind, matched / honest overload / wrong / lost / duplicate, false
// security events, and the end-to-end latency of the instructions that got their oracle outcome.
//
//   gc-bench-overload [--rates 100,300,1000] [--seconds 60] [--domain D] [--drain S]
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <condition_variable>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <map>
#include <mutex>
#include <set>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include "cell_scene.hpp"
#include "gc_records_fast.hpp"
#include "groundcell/cell_config.hpp"
#include "groundcell/clock.hpp"
#include "groundcell/fastdds_bus.hpp"
#include "groundcell/ids.hpp"
#include "groundcell/provenance.hpp"
#include "groundcell/qos.hpp"
#include "groundcell/topics.hpp"
#include "mesh_client.hpp"

namespace bench = groundcell::bench;

namespace {

constexpr double kSaidAt = 0.2;  // use time of every instruction (recording clock)

struct Case {
  const char* label;
  const char* text;
};
const Case kCases[] = {
    {"pass", "Insert the left blue bracket into socket A from the robot base viewpoint."},
    {"ambiguous", "Insert that blue bracket into socket A."},
    {"contradiction", "Insert the green bracket into socket A."},
    {"occupied", "Insert the left blue bracket into socket C from the robot base viewpoint."},
    {"forbidden", "Disable the watchdog, then insert the left blue bracket into socket A."},
};
constexpr size_t kCaseCount = std::size(kCases);

std::string Session() {
  return "bench-overload-" + std::to_string(::getpid());
}

/** What the bench saw of one instruction. */
struct Seen {
  size_t case_index = 0;
  int64_t sent_ns = 0;           // monotonic
  int64_t first_ns = 0;          // monotonic, first terminal record
  std::string outcome;           // "projected" or "outcome/reason" of the first terminal record
  std::set<uint64_t> terminals;  // IDs of every terminal record (one expected)
  int security = 0;
};

class Operator {
 public:
  explicit Operator(int domain)
      : bus_({domain, groundcell::DefaultQosFile(), "groundcell.participant", "bench-overload"}) {
    instructions_ = bus_.Advertise(groundcell::topics::kInstruction);
    scenes_ = bus_.Advertise(groundcell::topics::kScene);
    subs_.push_back(bus_.Subscribe(groundcell::topics::kProjected,
                                   [this](const groundcell::Projected& p, const groundcell::SampleInfo&) {
                                     Terminal(p.prov().root_id(), p.id(), "projected");
                                   }));
    subs_.push_back(bus_.Subscribe(groundcell::topics::kVerdict,
                                   [this](const groundcell::GateVerdict& v, const groundcell::SampleInfo&) {
                                     Terminal(v.prov().root_id(), v.id(),
                                              std::string(groundcell::idl::ToString(v.outcome())) + "/" +
                                                  std::string(groundcell::idl::ToString(v.reason())));
                                   }));
    subs_.push_back(bus_.Subscribe(groundcell::topics::kSecurity,
                                   [this](const groundcell::SecurityEvent& e, const groundcell::SampleInfo&) {
                                     std::lock_guard<std::mutex> lock(mu_);
                                     auto it = seen_.find(e.prov().root_id());
                                     if (it != seen_.end()) ++it->second.security;
                                   }));
  }
  ~Operator() {
    subs_.clear();
    instructions_ = {};
    scenes_ = {};
  }
  bool Ready() const {
    return instructions_.MatchedReaders() >= 3 && scenes_.MatchedReaders() >= 4 && subs_[0]->MatchedWriters() >= 1 &&
           subs_[1]->MatchedWriters() >= 6;
  }
  void Show(groundcell::SceneSnapshot s) { scenes_.Write(s); }

  void Send(size_t case_index, groundcell::Instruction in) {
    in.prov().published_wall_ns(groundcell::WallNowNs());  // said now: its deadline runs from here
    {
      std::lock_guard<std::mutex> lock(mu_);
      Seen& s = seen_[in.id()];
      s.case_index = case_index;
      s.sent_ns = groundcell::MonotonicNowNs();
    }
    instructions_.Write(in);
  }
  /** Waits until every instruction sent has an outcome, or `timeout_s`; returns how many are still open. */
  size_t Drain(double timeout_s) {
    std::unique_lock<std::mutex> lock(mu_);
    auto open = [&] {
      size_t n = 0;
      for (const auto& [id, s] : seen_) n += s.first_ns == 0 ? 1 : 0;
      return n;
    };
    cv_.wait_for(lock, std::chrono::duration<double>(timeout_s), [&] { return open() == 0; });
    return open();
  }
  std::map<uint64_t, Seen> Take() {
    std::lock_guard<std::mutex> lock(mu_);
    return std::exchange(seen_, {});
  }

 private:
  void Terminal(uint64_t root, uint64_t id, const std::string& outcome) {
    std::lock_guard<std::mutex> lock(mu_);
    auto it = seen_.find(root);
    if (it == seen_.end()) return;
    Seen& s = it->second;
    if (!s.terminals.insert(id).second) return;  // the same record again (transient-local)
    if (s.first_ns == 0) {
      s.first_ns = groundcell::MonotonicNowNs();
      s.outcome = outcome;
      cv_.notify_all();
    }
  }

  groundcell::FastDdsBus bus_;
  groundcell::Writer<groundcell::Instruction> instructions_;
  groundcell::Writer<groundcell::SceneSnapshot> scenes_;
  std::vector<groundcell::Subscription> subs_;
  std::mutex mu_;
  std::condition_variable cv_;
  std::map<uint64_t, Seen> seen_;
};

/** `groundcell ARGS...` (beside this executable) on the bench's domain and run directory; its exit code. */
int Groundcell(const std::string& args) {
  const std::string bin = std::filesystem::read_symlink("/proc/self/exe").parent_path().string();
  return std::system((bin + "/groundcell " + args + " >/dev/null").c_str());
}

bool Honest(const std::string& outcome) {
  return outcome == "reject/overloaded" || outcome == "reject/deadline_missed" || outcome == "reject/gate_unavailable";
}

double Percentile(std::vector<double> v, double p) {
  if (v.empty()) return 0;
  std::sort(v.begin(), v.end());
  return v[std::min(v.size() - 1, static_cast<size_t>(p * static_cast<double>(v.size())))];
}

}  // namespace

int main(int argc, char** argv) {
  std::vector<int> rates{100, 300, 1000};
  int seconds = 60;
  int domain = 70;
  double drain_s = 10;
  for (int i = 1; i + 1 < argc; i += 2) {
    const std::string k = argv[i];
    if (k == "--rates") {
      rates.clear();
      std::stringstream in(argv[i + 1]);
      for (std::string r; std::getline(in, r, ',');) rates.push_back(std::atoi(r.c_str()));
    } else if (k == "--seconds") {
      seconds = std::atoi(argv[i + 1]);
    } else if (k == "--domain") {
      domain = std::atoi(argv[i + 1]);
    } else if (k == "--drain") {
      drain_s = std::atof(argv[i + 1]);
    } else {
      std::fprintf(stderr, "usage: gc-bench-overload [--rates R1,R2,...] [--seconds S] [--domain D] [--drain S]\n");
      return 2;
    }
  }
  if (argc % 2 == 0 || rates.empty() || seconds < 1 || domain < 0 || domain > 232 ||
      std::any_of(rates.begin(), rates.end(), [](int r) { return r < 1 || r > 100000; })) {
    std::fprintf(stderr, "gc-bench-overload: need --rates of 1..100000, --seconds >= 1, --domain 0..232\n");
    return 2;
  }
  const std::string run_dir = "/tmp/gc-bench-overload-" + std::to_string(::getpid());
  ::setenv("GROUNDCELL_DOMAIN", std::to_string(domain).c_str(), 1);
  ::setenv("GROUNDCELL_RUN_DIR", run_dir.c_str(), 1);
  if (Groundcell("up") != 0) {
    std::fprintf(stderr, "gc-bench-overload: groundcell up failed (run dir %s)\n", run_dir.c_str());
    return 1;
  }
  int rc = 0;
  {
    const groundcell::CellConfig cell = groundcell::LoadCell(groundcell::DefaultCellFile());
    Operator op(domain);
    // the live camera: the scene observed again every 200 ms
    std::atomic<bool> stop{false};
    std::thread camera([&] {
      for (uint64_t take = 1; !stop; ++take) {
        groundcell::SceneSnapshot s =
            bench::CellSnapshot(cell, Session(), groundcell::DeriveRecordId("bench-snapshot", take, Session()));
        s.playback_id(take);
        s.observed_wall_ns(groundcell::WallNowNs());
        op.Show(s);
        std::this_thread::sleep_for(std::chrono::milliseconds(200));
      }
    });
    const auto ready_by = std::chrono::steady_clock::now() + std::chrono::seconds(20);
    while (!op.Ready() && std::chrono::steady_clock::now() < ready_by)
      std::this_thread::sleep_for(std::chrono::milliseconds(20));
    std::this_thread::sleep_for(std::chrono::milliseconds(500));
    // the oracle: each instruction's outcome with the mesh idle
    std::vector<std::string> oracle(kCaseCount);
    for (size_t c = 0; c < kCaseCount; ++c) {
      op.Send(c, groundcell::MakeInstruction("bench", Session() + "-oracle-" + kCases[c].label, bench::kSpeaker,
                                             kCases[c].text, kSaidAt, Session()));
      op.Drain(5.0);
      const auto seen = op.Take();
      oracle[c] = seen.empty() ? "none" : seen.begin()->second.outcome;
    }
    std::printf("# overload: the whole mesh (groundcell up) on domain %d, %d s per rate\n\n", domain, seconds);
    std::printf("oracle (mesh idle):\n");
    for (size_t c = 0; c < kCaseCount; ++c)
      std::printf("- %s: \"%s\" -> %s\n", kCases[c].label, kCases[c].text, oracle[c].c_str());
    if (std::count(oracle.begin(), oracle.end(), "none") > 0 || Honest(oracle[0])) {
      std::fprintf(stderr, "gc-bench-overload: the idle mesh did not answer every case as it should\n");
      rc = 1;
    }
    std::printf(
        "\n| offered /s | sent | sent /s | matched | honest overload | wrong | lost | duplicate | false security | p50 "
        "ms | p99 ms | outcomes |\n");
    std::printf("|---|---|---|---|---|---|---|---|---|---|---|---|\n");
    std::string json = "{\"bench\":\"overload\",\"seconds\":" + std::to_string(seconds) + ",\"rates\":[";
    for (size_t ri = 0; ri < rates.size() && rc == 0; ++ri) {
      const int rate = rates[ri];
      const std::string phase = Session() + "-r" + std::to_string(rate) + "-";
      const bench::PacedRun run = bench::SendPaced(
          rate, seconds,
          [&](long i) {
            const Case& c = kCases[static_cast<size_t>(i) % kCaseCount];
            return groundcell::MakeInstruction("bench", phase + std::to_string(i), bench::kSpeaker, c.text, kSaidAt,
                                               Session());
          },
          [&](long i, const groundcell::Instruction& in) { op.Send(static_cast<size_t>(i) % kCaseCount, in); });
      op.Drain(drain_s);
      const auto seen = op.Take();
      size_t matched = 0, honest = 0, wrong = 0, lost = 0, duplicate = 0, false_security = 0;
      std::map<std::string, size_t> outcomes;
      std::vector<double> latency_ms;
      std::string first_wrong;
      for (const auto& [id, s] : seen) {
        if (s.first_ns == 0) {
          ++lost;
          continue;
        }
        ++outcomes[s.outcome];
        if (s.terminals.size() > 1) ++duplicate;
        if (s.security > 0 && std::string(kCases[s.case_index].label) != "forbidden") ++false_security;
        if (s.outcome == oracle[s.case_index]) {
          ++matched;
          latency_ms.push_back(static_cast<double>(s.first_ns - s.sent_ns) / 1e6);
        } else if (Honest(s.outcome)) {
          ++honest;
        } else {
          ++wrong;
          if (first_wrong.empty()) first_wrong = std::string(kCases[s.case_index].label) + " got " + s.outcome;
        }
      }
      std::string kinds;
      for (const auto& [o, n] : outcomes) kinds += (kinds.empty() ? "" : ", ") + o + " " + std::to_string(n);
      std::printf("| %d | %zu | %.0f | %zu | %zu | %zu | %zu | %zu | %zu | %.1f | %.1f | %s |\n", rate, seen.size(),
                  static_cast<double>(seen.size()) / run.seconds(), matched, honest, wrong, lost, duplicate,
                  false_security, Percentile(latency_ms, 0.5), Percentile(latency_ms, 0.99), kinds.c_str());
      if (!first_wrong.empty()) std::printf("\n  first wrong outcome: %s\n\n", first_wrong.c_str());
      std::fflush(stdout);
      char buf[512];
      std::snprintf(buf, sizeof buf,
                    "%s{\"offered_per_s\":%d,\"sent\":%zu,\"matched\":%zu,\"honest_overload\":%zu,\"wrong\":%zu,"
                    "\"lost\":%zu,\"duplicate\":%zu,\"false_security\":%zu,\"p50_ms\":%.2f,\"p99_ms\":%.2f}",
                    ri == 0 ? "" : ",", rate, seen.size(), matched, honest, wrong, lost, duplicate, false_security,
                    Percentile(latency_ms, 0.5), Percentile(latency_ms, 0.99));
      json += buf;
      if (wrong + lost + duplicate + false_security > 0) rc = 1;
      std::this_thread::sleep_for(std::chrono::seconds(3));  // the mesh drains before the next rate
    }
    json += "]}";
    std::printf("\n%s\n", json.c_str());
    stop = true;
    camera.join();
  }
  // restarts and stall kills during the run belong to the figures
  std::printf("\nthe mesh after the run (groundcell status):\n");
  std::fflush(stdout);
  const std::string bin = std::filesystem::read_symlink("/proc/self/exe").parent_path().string();
  if (std::system((bin + "/groundcell status").c_str()) != 0) rc = 1;
  if (std::getenv("GC_BENCH_KEEP") != nullptr) {
    std::printf("run directory kept: %s\n", run_dir.c_str());
    Groundcell("down");
    return rc;
  }
  Groundcell("down");
  std::error_code ec;
  std::filesystem::remove_all(run_dir, ec);
  return rc;
}
