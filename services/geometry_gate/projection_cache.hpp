// Projections already made, by what they were made from. GeometryCore::Evaluate is a function of
// the proposal's skill chain (skills, arguments, goals, prohibitions) and of the snapshot it is
// judged against; never of a record's identity (ID, parent, lineage, provenance) or its evidence
// links (which name the turn's own records; the node checks their ages on every proposal, cached
// or not). So the same request on the same observation gets the same projection and is not
// planned again. Only projections are kept: the seeded planner finds the same path whatever the
// load (PlanPath.IsDeterministicForASeed), but a refusal may be its time backstop cutting an
// attempt short on a loaded machine, so a refused request is planned again. The key is over the
// records' CDR bytes (exact; JSON would fold NaN and infinities together). A change of the core
// that reads more of the proposal must key on it here too. Bounded: the oldest goes first.
#pragma once

#include <cstddef>
#include <deque>
#include <optional>
#include <string>
#include <unordered_map>

#include "gc_records_fast.hpp"
#include "geometry_gate_core.hpp"

namespace groundcell::geometry {

class ProjectionCache {
 public:
  explicit ProjectionCache(size_t capacity = 256) : capacity_(capacity) {}

  /** What a decision on `proposal` against `scene` is keyed by: SHA-256 of their CDR, identity and evidence left out. */
  static std::string Key(const groundcell::Proposal& proposal, const groundcell::SceneSnapshot& scene);

  /** The decision kept under `key`, if any (counted as a hit or a miss). */
  std::optional<GeometryDecision> Find(const std::string& key);
  /** Keeps `d` under `key` when it is a projection (d.pass); a refusal is not kept. */
  void Keep(const std::string& key, const GeometryDecision& d);

  size_t hits() const { return hits_; }
  size_t misses() const { return misses_; }
  size_t size() const { return kept_.size(); }
  size_t capacity() const { return capacity_; }

 private:
  size_t capacity_;
  std::unordered_map<std::string, GeometryDecision> kept_;
  std::deque<std::string> order_;
  size_t hits_ = 0, misses_ = 0;
};

}  // namespace groundcell::geometry
