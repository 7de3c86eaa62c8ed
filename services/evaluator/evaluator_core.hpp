// The independent evaluator's logic (issue "Approval, simulated execution and independent
// evaluation", item 4), without DDS and without any gate's code: it sees the records of the mesh
// only as JSON (the field-by-field view of the IDL, here read through Cyclone DDS), keeps those a
// turn's lineage is made of, and judges each execution's final record:
// - the goal predicates of the proposal on the simulated end state, with the task's tolerances
//   (scoring.hpp);
// - no avoided entity touched along the executed TCP and held-object paths;
// - the lineage from the instruction to the execution complete and unmerged: each stage's record
//   present, each one's parent the stage before, every ID distinct, the Sent's gate passes naming
//   exactly those records; the approved content hash equal on the projection (recomputed here),
//   the request, the decision, the Sent and every execution record;
// - every skill call in the allowlisted library (read here from the skill files), and the
//   execution's own success.
#pragma once

#include <cstdint>
#include <deque>
#include <map>
#include <optional>
#include <set>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "groundcell/signed_lineage.hpp"

#include "groundcell/asset_library.hpp"
#include "groundcell/cell_config.hpp"

namespace groundcell::evaluator {

/** One predicate as scored. */
struct Score {
  std::string predicate;
  bool pass = false;
  double axis_error_deg = 0, depth_m = 0, position_error_m = 0;
  std::string measured;
};

struct Verdict {
  uint64_t executed_id = 0;
  std::vector<Score> predicates;
  bool intent_parse_pass = false, entity_grounding_pass = false, goal_match = false,
       skill_preconditions_pass = false, geometry_pass = false, execution_success = false;
  bool lineage_complete = false, hashes_match = false, avoided_untouched = false;
  uint32_t non_allowlisted_calls = 0;
  double min_avoid_distance_m = 0;  // the executed paths' closest approach to an avoided entity (0: none avoided)
  std::vector<uint64_t> lineage;    // instruction ... final execution record
  bool pass = false;
  std::string detail;
  nlohmann::json prov;  // the final execution record's provenance
  /** A record the lineage needs had not arrived (records of different writers arrive in any order). */
  bool missing = false;
};

/** How long a judgement waits for a record of its lineage that has not arrived yet. */
inline constexpr int64_t kLineageWaitNs = 1'000'000'000;

/** name@version of every skill file in `dir` (`skill:` and `version:` of each *.yaml). */
std::set<std::string> ReadAllowlist(const std::string& dir);

class EvaluatorCore {
 public:
  EvaluatorCore(CellConfig cell, AssetLibrary assets, std::set<std::string> allowlist, size_t max_records = 20000);

  /**
   * A record of `topic` (its JSON), received at `now_ns`. Returns the verdicts now due: that of a
   * final execution record whose lineage is whole, and of any waiting one this record completed.
   * A final record whose lineage lacks a record waits for it up to kLineageWaitNs (Tick).
   */
  std::vector<Verdict> Add(const std::string& topic, const nlohmann::json& record, int64_t now_ns);
  /**
   * The same, for a record that carries a lineage: `full` is its complete JSON (wall-clock
   * fields and pass signatures, which canonical JSON leaves out), kept for the signed-lineage check.
   */
  std::vector<Verdict> Add(const std::string& topic, const nlohmann::json& record, const nlohmann::json& full,
                           int64_t now_ns);
  /**
   * Judge on a secure mesh (docs/security.md, "Signed lineage"): every pass of the Sent's lineage
   * signed by its gate, each walked record's ID derived from its content and parent and its full
   * content what its gate signed. A record whose full JSON was not given fails the check.
   */
  void RequireSignedLineage(LineageAuthority authority) { authority_ = std::move(authority); }
  /** The verdicts of final records that waited kLineageWaitNs for a missing record: judged as they are. */
  std::vector<Verdict> Tick(int64_t now_ns);

  /** Judges a final execution record with what has been kept. */
  Verdict Judge(const nlohmann::json& executed) const;

  size_t kept() const { return by_id_.size(); }

 private:
  struct Kept {
    std::string topic;
    nlohmann::json record;
    std::string full_sha256;   // LineageContentHash of its complete JSON ("" when not given)
    nlohmann::json lineage;    // its lineage with the signatures (null when not given)
  };
  /** On a secure mesh, "" when the walked records match the Sent's signed passes (RequireSignedLineage). */
  std::string SignedLineageProblem(const std::map<std::string, const Kept*>& stage) const;
  std::vector<Verdict> Keep(const std::string& topic, Kept kept, int64_t now_ns);
  const Kept* Find(uint64_t id) const;

  CellConfig cell_;
  AssetLibrary assets_;
  LineageAuthority authority_;
  std::set<std::string> allowlist_;
  size_t max_records_;
  std::map<uint64_t, Kept> by_id_;
  std::deque<uint64_t> order_;
  std::map<uint64_t, std::pair<nlohmann::json, int64_t>> waiting_;  // final execution ID -> (record, since)
  std::map<uint64_t, nlohmann::json> scenes_;  // snapshot ID -> snapshot (the last 64)
  std::deque<uint64_t> scene_order_;
};

/**
 * The content hash of a projection recomputed from its JSON: SHA-256 of its canonical JSON with
 * its ID, provenance, lineage and hash emptied (what the geometry gate hashed).
 */
std::string ProjectionHashOf(const nlohmann::json& projected_canonical);

}  // namespace groundcell::evaluator
