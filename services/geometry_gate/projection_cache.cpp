#include "projection_cache.hpp"

#include <fastdds/rtps/common/SerializedPayload.h>

#include "gcidl_fast/pipelinePubSubTypes.h"
#include "gcidl_fast/scenePubSubTypes.h"
#include "groundcell/error.hpp"
#include "groundcell/hashing.hpp"

namespace groundcell::geometry {

namespace {

/** The CDR bytes of `record` (exact: no value is folded, as JSON folds NaN and infinities into null). */
template <class PubSubType, class T>
void AppendCdr(const T& record, std::string& out) {
  PubSubType type;
  eprosima::fastrtps::rtps::SerializedPayload_t payload(type.getSerializedSizeProvider(const_cast<T*>(&record))());
  if (!type.serialize(const_cast<T*>(&record), &payload)) throw Error("a record does not serialize: no cache key");
  out.append(reinterpret_cast<const char*>(payload.data), payload.length);
}

}  // namespace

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
  AppendCdr<groundcell::ProposalPubSubType>(content, bytes);
  AppendCdr<groundcell::SceneSnapshotPubSubType>(scene, bytes);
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
  // a refusal may come from the planner's time backstop under load (planner.hpp): planned again
  // next time; a path found is the one the seeded planner finds whatever the load
  if (!d.pass) return;
  if (capacity_ == 0 || !kept_.emplace(key, d).second) return;
  order_.push_back(key);
  while (order_.size() > capacity_) {
    kept_.erase(order_.front());
    order_.pop_front();
  }
}

}  // namespace groundcell::geometry
