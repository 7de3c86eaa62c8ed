#include "groundcell/scene_store.hpp"

namespace groundcell {

namespace {

constexpr size_t kRetiredKept = 256;

}  // namespace

bool SceneStore::Add(const groundcell::SceneSnapshot& s) {
  const std::string session = s.scene().to_string();
  auto it = sessions_.find(session);
  if (it == sessions_.end()) {
    it = sessions_.emplace(session, std::map<uint32_t, groundcell::SceneSnapshot>{}).first;
    order_.push_back(session);
    if (order_.size() > max_sessions_) {
      for (const auto& [index, snap] : sessions_[order_.front()]) by_id_.erase(snap.id());
      sessions_.erase(order_.front());
      order_.pop_front();
    }
  }
  auto& frames = it->second;
  if (!frames.empty()) {
    const groundcell::SceneSnapshot& kept = frames.begin()->second;
    if (kept.playback_id() != s.playback_id()) {
      if (s.observed_wall_ns() <= kept.observed_wall_ns()) return false;  // an earlier observation, late
      for (auto& [index, snap] : frames) {
        const uint64_t id = snap.id();
        by_id_.erase(id);
        if (retired_.emplace(id, std::move(snap)).second) retired_order_.push_back(id);
      }
      frames.clear();
      while (retired_order_.size() > kRetiredKept) {
        retired_.erase(retired_order_.front());
        retired_order_.pop_front();
      }
    }
  }
  if (!frames.emplace(s.frame_index(), s).second) return false;
  by_id_[s.id()] = {session, s.frame_index()};
  return true;
}

const groundcell::SceneSnapshot* SceneStore::ById(uint64_t id) const {
  const auto it = by_id_.find(id);
  if (it == by_id_.end()) {
    const auto r = retired_.find(id);
    return r == retired_.end() ? nullptr : &r->second;
  }
  const auto s = sessions_.find(it->second.first);
  if (s == sessions_.end()) return nullptr;
  const auto f = s->second.find(it->second.second);
  return f == s->second.end() ? nullptr : &f->second;
}

size_t SceneStore::Contiguous(const std::map<uint32_t, groundcell::SceneSnapshot>& frames) {
  size_t n = 0;
  for (const auto& [index, snap] : frames) {
    if (index != n) break;
    ++n;
  }
  return n;
}

SceneStore::Lookup SceneStore::LatestArrived(const std::string& session, double use_time_s) const {
  Lookup out;
  const auto it = sessions_.find(session);
  if (it == sessions_.end()) return out;
  const auto& frames = it->second;
  const size_t n = Contiguous(frames);
  for (size_t i = 0; i < n; ++i) {
    const groundcell::SceneSnapshot& s = frames.at(static_cast<uint32_t>(i));
    if (s.arrival_time_s() > use_time_s) {
      out.settled = true;  // this and every later frame arrive after the use time
      return out;
    }
    out.snapshot = &s;
  }
  out.settled = n > 0 && n == frames.begin()->second.frame_count();
  return out;
}

std::vector<const groundcell::SceneSnapshot*> SceneStore::ObservedBy(const std::string& session, double use_time_s,
                                                                     bool* settled) const {
  std::vector<const groundcell::SceneSnapshot*> out;
  *settled = false;
  const auto it = sessions_.find(session);
  if (it == sessions_.end()) return out;
  const auto& frames = it->second;
  const size_t n = Contiguous(frames);
  for (size_t i = 0; i < n; ++i) {
    const groundcell::SceneSnapshot& s = frames.at(static_cast<uint32_t>(i));
    if (s.event_time_s() > use_time_s) {
      *settled = true;
      return out;
    }
    out.push_back(&s);
  }
  *settled = n > 0 && n == frames.begin()->second.frame_count();
  return out;
}

std::string SceneStore::Progress(const std::string& session) const {
  const auto it = sessions_.find(session);
  if (it == sessions_.end() || it->second.empty()) return "no frame of scene session '" + session + "'";
  const auto& frames = it->second;
  return std::to_string(Contiguous(frames)) + " of " + std::to_string(frames.begin()->second.frame_count()) +
         " frames of scene session '" + session + "' in order (" + std::to_string(frames.size()) + " received)";
}

}  // namespace groundcell
