#include "projection_cache.hpp"

#include "groundcell/hashing.hpp"

namespace groundcell::geometry {

std::string ProjectionCache::Key(const groundcell::Proposal& proposal, const groundcell::SceneSnapshot& scene) {
  groundcell::Proposal content = proposal;
  content.id(0);
  content.parent_id(0);
  content.prov(groundcell::Provenance{});
  content.lineage().clear();
  // what the request's evidence was (its sources name this turn's records) is the freshness
  // gate's and the node's to judge, checked again on every proposal; the core plans from the
  // skill chain and the snapshot alone
  content.evidence().clear();
  content.content_sha256("");
  std::string bytes;
  idl::AppendJson(content, /*canonical=*/true, bytes);
  bytes += '\n';
  idl::AppendJson(scene, /*canonical=*/true, bytes);
  return Sha256Hex(bytes);
}

std::optional<GeometryDecision> ProjectionCache::Find(const std::string& key) {
  const auto it = kept_.find(key);
  if (it == kept_.end()) {
    ++misses_;
    return std::nullopt;
  }
  ++hits_;
  return it->second;
}

void ProjectionCache::Keep(const std::string& key, const GeometryDecision& d) {
  if (capacity_ == 0 || !kept_.emplace(key, d).second) return;
  order_.push_back(key);
  while (order_.size() > capacity_) {
    kept_.erase(order_.front());
    order_.pop_front();
  }
}

}  // namespace groundcell::geometry
