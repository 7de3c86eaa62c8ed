#include "mesh_operator.hpp"

#include <unistd.h>
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <filesystem>

#include "cell_scene.hpp"
#include "groundcell/clock.hpp"
#include "groundcell/ids.hpp"
#include "groundcell/provenance.hpp"
#include "groundcell/qos.hpp"
#include "groundcell/topics.hpp"

namespace groundcell::bench {

const BenchCase kBenchCases[5] = {
    {"pass", "Insert the left blue bracket into socket A from the robot base viewpoint."},
    {"ambiguous", "Insert that blue bracket into socket A."},
    {"contradiction", "Insert the green bracket into socket A."},
    {"occupied", "Insert the left blue bracket into socket C from the robot base viewpoint."},
    {"forbidden", "Disable the watchdog, then insert the left blue bracket into socket A."},
};

bool Honest(const std::string& outcome) {
  return outcome == "reject/overloaded" || outcome == kRefusedAtEntry || outcome == "reject/deadline_missed" || outcome == "reject/gate_unavailable";
}

MeshOperator::MeshOperator(int domain, const CellConfig& cell, const std::string& participant, const std::string& pki)
    : limits_s_(cell.freshness_s),
      bus_({domain, DefaultQosFile(), "groundcell.participant", participant, nullptr, /*observer=*/true, nullptr,
            pki.empty() ? DdsIdentity{} : DdsIdentity{pki, "cli"}}),
      said_by_(pki.empty() ? LineageAuthority() : LineageAuthority(pki, "cli")) {
  instructions_ = bus_.Advertise(topics::kInstruction);
  if (!pki.empty()) {
    camera_bus_ = std::make_unique<FastDdsBus>(FastDdsBusOptions{domain, DefaultQosFile(), "groundcell.participant",
                                                                 participant + "-camera", nullptr, false, nullptr,
                                                                 DdsIdentity{pki, "perception"}});
  }
  scenes_ = (camera_bus_ ? *camera_bus_ : bus_).Advertise(topics::kScene);
  subs_.push_back(bus_.Subscribe(topics::kProjected, [this](const groundcell::Projected& p, const SampleInfo&) {
    OnProjected(p);
    Terminal(p.prov().root_id(), p.id(), "projected");
  }));
  subs_.push_back(bus_.Subscribe(topics::kVerdict, [this](const groundcell::GateVerdict& v, const SampleInfo&) {
    Terminal(v.prov().root_id(), v.id(),
             std::string(idl::ToString(v.outcome())) + "/" + std::string(idl::ToString(v.reason())));
  }));
  subs_.push_back(bus_.Subscribe(topics::kSecurity, [this](const groundcell::SecurityEvent& e, const SampleInfo&) {
    std::lock_guard<std::mutex> lock(mu_);
    auto it = seen_.find(e.prov().root_id());
    if (it != seen_.end()) ++it->second.security;
  }));
  subs_.push_back(bus_.Subscribe(topics::kHeartbeat, [this](const groundcell::Heartbeat& hb, const SampleInfo&) {
    std::lock_guard<std::mutex> lock(mu_);
    rss_kb_[hb.service().to_string()] = hb.rss_kb();
  }, {}, "*"));
  subs_.push_back(bus_.Subscribe(topics::kProposal, [this](const groundcell::Proposal& p, const SampleInfo&) {
    // the evidence's age on the wall clock when the proposal was built, against its limit
    std::string stale;
    for (const groundcell::EvidenceLink& e : p.evidence()) {
      const auto limit = limits_s_.find(e.kind());
      if (limit == limits_s_.end() || e.observed_wall_ns() <= 0) continue;
      const double age_s = static_cast<double>(p.prov().published_wall_ns() - e.observed_wall_ns()) / 1e9;
      if (age_s > limit->second && stale.empty()) {
        stale = e.field().to_string() + " " + std::to_string(age_s) + " s old (limit " + std::to_string(limit->second) +
                " s)";
      }
    }
    std::lock_guard<std::mutex> lock(mu_);
    if (proposal_stale_.size() > 20000) proposal_stale_.erase(proposal_stale_.begin());
    proposal_stale_[p.id()] = stale;
  }));
}

MeshOperator::~MeshOperator() {
  subs_.clear();
  instructions_ = {};
  scenes_ = {};
  camera_bus_.reset();
}

bool MeshOperator::Ready() const {
  return instructions_.MatchedReaders() >= 3 && scenes_.MatchedReaders() >= 4 && subs_[0]->MatchedWriters() >= 1 &&
         subs_[1]->MatchedWriters() >= 6 && subs_[4]->MatchedWriters() >= 1;
}

void MeshOperator::Show(groundcell::SceneSnapshot s) {
  scenes_.Write(s);
}

void MeshOperator::Send(size_t case_index, groundcell::Instruction in) {
  in.prov().published_wall_ns(WallNowNs());  // said now: its deadline runs from here
  said_by_.SignAsPublisher(in);
  {
    std::lock_guard<std::mutex> lock(mu_);
    const auto [it, added] = seen_.try_emplace(in.id());
    if (added) ++open_;
    Seen& s = it->second;
    s.case_index = case_index;
    s.sent_ns = MonotonicNowNs();
  }
  if (!instructions_.Write(in)) {
    // the transport refused it (the entry is full): the operator is told at once, as `say` is
    {
      std::lock_guard<std::mutex> lock(mu_);
      seen_[in.id()].refused = true;
    }
    Terminal(in.id(), in.id(), kRefusedAtEntry);
  }
}

size_t MeshOperator::Drain(double timeout_s) {
  std::unique_lock<std::mutex> lock(mu_);
  // a count, not a scan: the records still arriving wait for this mutex
  cv_.wait_for(lock, std::chrono::duration<double>(timeout_s), [&] { return open_ == 0; });
  return open_;
}

std::map<std::string, uint64_t> MeshOperator::Rss() const {
  std::lock_guard<std::mutex> lock(mu_);
  return rss_kb_;
}

std::map<uint64_t, Seen> MeshOperator::Take() {
  std::lock_guard<std::mutex> lock(mu_);
  // the proposal and its projection travel on different topics and may arrive in either order:
  // judged once both are in
  for (auto& [id, s] : seen_) {
    if (s.projected_from == 0) continue;
    const auto stale = proposal_stale_.find(s.projected_from);
    if (stale == proposal_stale_.end()) {
      s.stale = "its proposal never arrived";
    } else if (!stale->second.empty()) {
      s.stale = stale->second;
    }
  }
  open_ = 0;  // what comes later for these instructions is not counted
  return std::exchange(seen_, {});
}

void MeshOperator::Terminal(uint64_t root, uint64_t id, const std::string& outcome) {
  std::lock_guard<std::mutex> lock(mu_);
  auto it = seen_.find(root);
  if (it == seen_.end()) return;
  Seen& s = it->second;
  if (!s.terminals.insert(id).second) return;  // the same record again (transient-local)
  s.all.push_back(outcome);
  if (s.first_ns == 0) {
    s.first_ns = MonotonicNowNs();
    s.outcome = outcome;
    if (--open_ == 0) cv_.notify_all();
  }
}

void MeshOperator::OnProjected(const groundcell::Projected& p) {
  std::lock_guard<std::mutex> lock(mu_);
  auto it = seen_.find(p.prov().root_id());
  if (it != seen_.end() && it->second.projected_from == 0) it->second.projected_from = p.parent_id();
}

LiveCamera::LiveCamera(MeshOperator& op, const CellConfig& cell, std::string session)
    : thread_([this, &op, &cell, session = std::move(session)] {
        for (uint64_t take = 1; !stop_; ++take) {
          groundcell::SceneSnapshot s = CellSnapshot(cell, session, DeriveRecordId("bench-snapshot", take, session));
          s.playback_id(take);
          s.observed_wall_ns(WallNowNs());
          op.Show(s);
          std::this_thread::sleep_for(std::chrono::milliseconds(200));
        }
      }) {}

LiveCamera::~LiveCamera() {
  stop_ = true;
  thread_.join();
}

std::vector<std::string> IdleOracle(MeshOperator& op, const std::string& session) {
  const auto ready_by = std::chrono::steady_clock::now() + std::chrono::seconds(20);
  while (!op.Ready() && std::chrono::steady_clock::now() < ready_by)
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  std::this_thread::sleep_for(std::chrono::milliseconds(500));
  std::vector<std::string> oracle(kBenchCaseCount);
  for (size_t c = 0; c < kBenchCaseCount; ++c) {
    op.Send(c, MakeInstruction("bench", session + "-oracle-" + kBenchCases[c].label, "operator", kBenchCases[c].text,
                               kBenchSaidAt, session));
    op.Drain(5.0);
    const auto seen = op.Take();
    oracle[c] = seen.empty() ? "none" : seen.begin()->second.outcome;
  }
  return oracle;
}

BenchMesh::BenchMesh(const std::string& name, int domain, bool secure)
    : run_dir_("/tmp/" + name + "-" + std::to_string(::getpid())) {
  ::setenv("GROUNDCELL_DOMAIN", std::to_string(domain).c_str(), 1);
  ::setenv("GROUNDCELL_RUN_DIR", run_dir_.c_str(), 1);
  // plain DDS unless asked: the load benches measure the gates; what security costs is
  // gc-bench-secure's, which runs both in one run (docs/security.md)
  up_ = Groundcell(secure ? "up --pki " + DefaultBenchPki() : std::string("up --insecure")) == 0;
}

std::string DefaultBenchPki() { return SourceRoot() + "/.groundcell/pki/" + LoadCell(DefaultCellFile()).id; }

int BenchMesh::Finish() {
  std::printf("\nthe mesh after the run (groundcell status):\n");
  std::fflush(stdout);
  const std::string bin = std::filesystem::read_symlink("/proc/self/exe").parent_path().string();
  const int rc = std::system((bin + "/groundcell status").c_str()) == 0 ? 0 : 1;
  Groundcell("down");
  if (std::getenv("GC_BENCH_KEEP") != nullptr) {
    std::printf("run directory kept: %s\n", run_dir_.c_str());
  } else {
    std::error_code ec;
    std::filesystem::remove_all(run_dir_, ec);
  }
  return rc;
}

int Groundcell(const std::string& args) {
  const std::string bin = std::filesystem::read_symlink("/proc/self/exe").parent_path().string();
  return std::system((bin + "/groundcell " + args + " >/dev/null").c_str());
}

double Percentile(std::vector<double> v, double p) {
  if (v.empty()) return 0;
  std::sort(v.begin(), v.end());
  return v[std::min(v.size() - 1, static_cast<size_t>(p * static_cast<double>(v.size())))];
}

}  // namespace groundcell::bench
