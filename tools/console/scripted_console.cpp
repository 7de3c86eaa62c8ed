#include "scripted_console.hpp"

#include <chrono>

#include "gc_records_fast.hpp"
#include "groundcell/clock.hpp"
#include "groundcell/topics.hpp"

namespace groundcell::console {

ScriptedConsole::ScriptedConsole(int domain, const std::string& qos_file, std::string approver,
                                 ObserveAgain observe_again, const std::string& pki_dir)
    : approver_(std::move(approver)),
      observe_again_(std::move(observe_again)),
      signer_(pki_dir.empty() ? LineageAuthority() : LineageAuthority(pki_dir, "console-" + approver_)),
      bus_(std::make_unique<FastDdsBus>(
          FastDdsBusOptions{domain, qos_file, "groundcell.participant", "console-scripted", nullptr, false, nullptr,
                            DdsIdentity{pki_dir, "console-" + approver_}})) {
  decisions_ = bus_->Advertise(topics::kApprovalDecision);
  requests_ = bus_->Subscribe(topics::kApprovalRequest,
                              [this](const groundcell::ApprovalRequest& r, const SampleInfo&) { OnRequest(r); });
  worker_ = std::thread([this] { Work(); });
}

ScriptedConsole::~ScriptedConsole() {
  {
    std::lock_guard<std::mutex> lock(mu_);
    stop_ = true;
  }
  cv_.notify_all();
  worker_.join();
  requests_ = {};
  decisions_ = {};
  bus_.reset();
}

void ScriptedConsole::Expect(const std::string& dialogue, const ScriptedApproval& a) {
  std::lock_guard<std::mutex> lock(mu_);
  scripts_[dialogue] = a;
}

bool ScriptedConsole::WaitReady(double timeout_s) {
  const auto end = std::chrono::steady_clock::now() + std::chrono::duration<double>(timeout_s);
  while (std::chrono::steady_clock::now() < end) {
    if (decisions_.MatchedReaders() > 0 && requests_->MatchedWriters() > 0) return true;
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
  return false;
}

std::vector<ScriptedConsole::Acted> ScriptedConsole::ActedOn(const std::string& dialogue) {
  std::lock_guard<std::mutex> lock(mu_);
  const auto it = acted_.find(dialogue);
  return it == acted_.end() ? std::vector<Acted>{} : it->second;
}

bool ScriptedConsole::Settle(const std::string& dialogue, double timeout_s) {
  std::unique_lock<std::mutex> lock(mu_);
  return cv_.wait_for(lock, std::chrono::duration<double>(timeout_s), [&] {
    for (const auto& [id, job] : jobs_) {
      if (!job.done && job.request.prov().dialogue().to_string() == dialogue) return false;
    }
    return true;
  });
}

void ScriptedConsole::OnRequest(const groundcell::ApprovalRequest& r) {
  std::lock_guard<std::mutex> lock(mu_);
  if (jobs_.count(r.id()) != 0) return;  // a transient-local repeat
  const auto script = scripts_.find(r.prov().dialogue().to_string());
  if (script == scripts_.end()) return;  // not ours to decide
  Job job;
  job.request = r;
  job.script = script->second;
  job.received_wall_ns = WallNowNs();
  job.at = ScriptedDecisionTime(job.script, job.received_wall_ns, r.expires_wall_ns());
  jobs_.emplace(r.id(), std::move(job));
  cv_.notify_all();
}

void ScriptedConsole::Work() {
  std::unique_lock<std::mutex> lock(mu_);
  while (!stop_) {
    int64_t next = INT64_MAX;
    Job* due = nullptr;
    const int64_t now = WallNowNs();
    for (auto& [id, job] : jobs_) {
      if (job.done || job.deciding) continue;
      if (!job.at) {  // timeout: never decides; recorded once
        job.done = true;
        acted_[job.request.prov().dialogue().to_string()].push_back(
            {job.request.id(), 0, job.script.decision, job.received_wall_ns, 0});
        cv_.notify_all();
        continue;
      }
      if (*job.at <= now) {
        due = &job;
        break;
      }
      next = std::min(next, *job.at);
    }
    if (due != nullptr) {
      Job job = *due;
      due->at.reset();  // taken: not due again
      due->deciding = true;
      const uint64_t id = job.request.id();
      lock.unlock();
      Decide(job);  // outside the lock: observing the scene again waits for perception
      lock.lock();
      jobs_.at(id).done = true;
      jobs_.at(id).deciding = false;
      cv_.notify_all();
      continue;
    }
    if (next == INT64_MAX) {
      cv_.wait(lock);
    } else {
      cv_.wait_for(lock, std::chrono::nanoseconds(next - now));
    }
  }
}

void ScriptedConsole::Decide(Job& job) {
  const std::string dialogue = job.request.prov().dialogue().to_string();
  if (!job.script.scene.empty() && observe_again_) observe_again_(dialogue, job.script.scene);
  const std::string approver = job.script.approver.empty() ? approver_ : job.script.approver;
  const std::string& hash = job.request.content_sha256().to_string();
  const bool deny = job.script.decision == "deny";
  const std::string shown = job.script.decision == "wrong_hash" ? OtherHash(hash) : hash;
  const int64_t now = WallNowNs();
  groundcell::ApprovalDecision d =
      MakeDecision(job.request, kConsoleName, approver, deny ? DECISION_DENY : DECISION_APPROVE, shown,
                   deny ? (job.script.deny_reason.empty() ? DenyReasons().front() : job.script.deny_reason) : "", now);
  signer_.SignAsPublisher(d);  // as its identity, console-APPROVER
  decisions_.Write(d);
  std::lock_guard<std::mutex> lock(mu_);
  acted_[dialogue].push_back({job.request.id(), d.id(), job.script.decision, job.received_wall_ns, now});
  cv_.notify_all();
}

}  // namespace groundcell::console
