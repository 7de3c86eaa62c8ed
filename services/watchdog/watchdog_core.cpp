#include "watchdog_core.hpp"

#include <algorithm>

namespace groundcell::watchdog {

groundcell::ServiceState WatchdogCore::Change(Entry& e, groundcell::HealthState to, int64_t now_wall_ns,
                                              const std::string& detail) {
  groundcell::ServiceState s;
  s.service_key(e.key);
  s.service(e.service);
  s.previous(e.health);
  s.health(to);
  s.pid(e.pid);
  s.last_seq(e.last_seq);
  s.last_heartbeat_wall_ns(e.last_heartbeat_wall_ns);
  s.changed_wall_ns(now_wall_ns);
  s.detail(detail.substr(0, 128));
  s.processed(e.processed);
  s.pending(e.pending);
  s.oldest_pending_ms(e.oldest_pending_ms);
  const bool available = to == groundcell::HEALTH_STATE_ALIVE;
  if (!available) e.available_since_wall_ns = 0;
  if (available && e.available_since_wall_ns == 0) e.available_since_wall_ns = now_wall_ns;
  e.health = to;
  return s;
}

std::optional<groundcell::ServiceState> WatchdogCore::OnHeartbeat(const groundcell::Heartbeat& hb, uint64_t instance,
                                                                  int64_t now_wall_ns) {
  key_of_instance_[instance] = hb.service_key();
  Entry& e = by_key_[hb.service_key()];
  const bool first = e.health == groundcell::HEALTH_STATE_NONE;
  const uint32_t old_pid = e.pid;
  e.key = hb.service_key();
  e.service = hb.service();
  e.pid = hb.pid();
  e.last_seq = hb.seq();
  e.last_heartbeat_wall_ns = now_wall_ns;
  e.processed = hb.processed();
  e.pending = hb.pending();
  e.oldest_pending_ms = hb.oldest_pending_ms();
  // a process first seen, or a new one (restarted within a heartbeat deadline, so never seen lost),
  // has been available since it started
  const int64_t started = hb.started_wall_ns() > 0 ? std::min(hb.started_wall_ns(), now_wall_ns) : now_wall_ns;
  if (first) e.available_since_wall_ns = started;
  if (old_pid != 0 && old_pid != e.pid && e.available_since_wall_ns != 0) {
    e.available_since_wall_ns = std::max<int64_t>(started, e.available_since_wall_ns + 1);
  }
  if (hb.health() == groundcell::HEALTH_STATE_STOPPING) {
    if (e.health == groundcell::HEALTH_STATE_STOPPED) return std::nullopt;
    return Change(e, groundcell::HEALTH_STATE_STOPPED, now_wall_ns, "stopped cleanly");
  }
  // health is progress: work that waits longer than any stage may take means nothing moves
  const bool stalled = e.pending > 0 && e.oldest_pending_ms > stall_ms_;
  if (stalled && e.health != groundcell::HEALTH_STATE_STALLED) {
    return Change(e, groundcell::HEALTH_STATE_STALLED, now_wall_ns,
                  std::to_string(e.pending) + " inputs wait, the oldest for " + std::to_string(e.oldest_pending_ms) +
                      " ms; nothing moves");
  }
  if (stalled) return std::nullopt;
  if (e.health == groundcell::HEALTH_STATE_STALLED) {
    return Change(e, groundcell::HEALTH_STATE_ALIVE, now_wall_ns, "progressing again");
  }
  if (first) return Change(e, groundcell::HEALTH_STATE_ALIVE, now_wall_ns, "first heartbeat");
  if (e.health != groundcell::HEALTH_STATE_ALIVE) {
    const std::string why = e.health == groundcell::HEALTH_STATE_LOST ? "back after lost" : "back after stop";
    return Change(e, groundcell::HEALTH_STATE_ALIVE, now_wall_ns,
                  why + (old_pid != e.pid ? " (pid " + std::to_string(old_pid) + " -> " + std::to_string(e.pid) + ")"
                                          : std::string()));
  }
  if (old_pid != e.pid) {
    return Change(e, groundcell::HEALTH_STATE_ALIVE, now_wall_ns,
                  "restarted within a deadline (pid " + std::to_string(old_pid) + " -> " + std::to_string(e.pid) + ")");
  }
  return std::nullopt;
}

std::optional<groundcell::ServiceState> WatchdogCore::OnDeadlineMissed(uint64_t instance, int64_t now_wall_ns) {
  auto k = key_of_instance_.find(instance);
  if (k == key_of_instance_.end()) return std::nullopt;
  Entry& e = by_key_[k->second];
  if (e.health != groundcell::HEALTH_STATE_ALIVE && e.health != groundcell::HEALTH_STATE_STALLED) return std::nullopt;
  const int64_t silent_ms = (now_wall_ns - e.last_heartbeat_wall_ns) / 1000000;
  return Change(e, groundcell::HEALTH_STATE_LOST, now_wall_ns,
                "heartbeat deadline missed; silent for " + std::to_string(silent_ms) + " ms");
}

groundcell::HealthState WatchdogCore::HealthOf(const std::string& service) const {
  for (const auto& [key, e] : by_key_) {
    if (e.service == service) return e.health;
  }
  return groundcell::HEALTH_STATE_NONE;
}

int64_t WatchdogCore::AvailableSince(const std::string& service) const {
  for (const auto& [key, e] : by_key_) {
    if (e.service == service) return e.available_since_wall_ns;
  }
  return 0;
}

std::vector<groundcell::ServiceState> WatchdogCore::States() const {
  std::vector<groundcell::ServiceState> out;
  for (const auto& [key, e] : by_key_) {
    groundcell::ServiceState s;
    s.service_key(e.key);
    s.service(e.service);
    s.health(e.health);
    s.pid(e.pid);
    s.last_seq(e.last_seq);
    s.last_heartbeat_wall_ns(e.last_heartbeat_wall_ns);
    out.push_back(s);
  }
  // fixed_string has no operator<: a.service() < b.service() would compare its const char* pointers
  std::sort(out.begin(), out.end(),
            [](const auto& a, const auto& b) { return a.service().to_string() < b.service().to_string(); });
  return out;
}

}  // namespace groundcell::watchdog
