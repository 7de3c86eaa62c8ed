// Wall-clock deadlines of a turn (docs/architecture.md, "Deadlines"). A turn (one instruction
// or one answer, and every record that descends from it) must reach a terminal outcome by its
// deadline: when it was said plus the cell's end-to-end budget. Each record it produces must be
// answered by the stage it goes to within that stage's budget, never past the deadline: its
// expiry. A gate refuses an input that expired before or during its work with
// reject(deadline_missed) and never publishes an expired record; the watchdog closes a turn
// whose gate never answered (deadline_missed, or gate_unavailable when that gate is lost).
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "gcidl_fast/pipeline.h"
#include "groundcell/cell_config.hpp"
#include "groundcell/qos.hpp"

namespace groundcell {

/**
 * How long after a record's expiry the stage holding it may still close its turn itself
 * (deadline_missed); past it the watchdog closes the turn, and a stage that wakes up late (it was
 * stopped) stays silent so the turn keeps a single outcome.
 */
inline constexpr int64_t kCloseGraceNs = 50'000'000;

/**
 * Whether closing the turn of a record held with provenance `held` is the watchdog's, not the
 * holding stage's, at `now_wall_ns`: the record belongs to a turn the watchdog follows (it has a
 * turn and its own expiry) and the grace after that expiry is over.
 */
inline bool LeftToWatchdog(const groundcell::Provenance& held, int64_t now_wall_ns) {
  return held.turn_id() != 0 && held.expires_wall_ns() > 0 && now_wall_ns > held.expires_wall_ns() + kCloseGraceNs;
}

/** Sets a turn's identity, deadline and expiry on the provenance of the record that starts it (instruction, answer). */
void StartTurn(groundcell::Provenance& prov, uint64_t turn_id, const Budgets& budgets, int64_t now_wall_ns);

/**
 * The deadline of a turn started by a record with provenance `said`: when it was published (now,
 * if it does not say) plus the end-to-end budget, or sooner if the record asked for less.
 */
int64_t TurnDeadline(const groundcell::Provenance& said, const Budgets& budgets, int64_t now_wall_ns);

/**
 * Provenance of a record `publisher` publishes now for an input with provenance `in`: the same
 * root, dialogue, turn and deadline; expiry now + `next_budget_s` (the budget of the stage the
 * record goes to), never past the deadline. `next_budget_s` <= 0: a terminal record, no expiry.
 */
groundcell::Provenance ChildProvenance(const std::string& publisher, const groundcell::Provenance& in,
                                       const groundcell::VersionTuple& versions, double use_time_s,
                                       double next_budget_s, int64_t now_wall_ns);

/** Whether a record with provenance `p` has expired at `now_wall_ns` (0 = no expiry: never). */
inline bool Expired(const groundcell::Provenance& p, int64_t now_wall_ns) {
  return p.expires_wall_ns() > 0 && now_wall_ns >= p.expires_wall_ns();
}

/** "its expiry passed 12.5 ms ago (budget of grounding: 750 ms)": for verdict details. */
std::string ExpiredDetail(const groundcell::Provenance& p, int64_t now_wall_ns);

/**
 * The first piece of `evidence` whose wall-clock age at `now_wall_ns` is past the cell's limit
 * for its kind ("instance 3 (pose) was observed 1.204 s ago on the wall clock, past the
 * instance limit of 1.000 s"), or "" when none is. Evidence the freshness gate passed that is
 * past its limit later aged while its record waited in the mesh: a gate about to publish on it
 * refuses with deadline_missed (docs/architecture.md, "Evidence that aged in the mesh").
 */
std::string EvidencePastWallLimit(const std::vector<groundcell::EvidenceLink>& evidence, const CellConfig& cell,
                                  int64_t now_wall_ns);

/**
 * The terminal verdict of a turn that ran out of time while `stage` held its record `parent_id`:
 * reason deadline_missed (the stage did not answer in time) or gate_unavailable (it is lost or
 * stalled). Its ID depends on the turn only, so a gate and the watchdog closing the same turn
 * give one outcome.
 */
groundcell::GateVerdict MakeDeadlineVerdict(const std::string& publisher, Stage stage, uint64_t parent_id,
                                            const groundcell::Provenance& in,
                                            const std::vector<groundcell::GatePass>& lineage, Reason reason,
                                            const std::string& detail, int64_t now_wall_ns);

/**
 * The stage that answers records of `topic` ("gc/intent" -> grounding; "gc/approval_request" ->
 * approval, which ends the request); STAGE_NONE when none does.
 */
Stage ConsumerOf(std::string_view topic);

/**
 * Where records of `topic` stand on the path of a turn (instruction and answer 0, candidate 1 ...
 * projected 6, approval request 7, sent 8, executed 9, evaluation 10); -1 for a topic off the path.
 */
int PathPosition(std::string_view topic);

/**
 * Where the QoS profiles of the path's topics disagree with the cell's budgets, one line each;
 * empty when they agree. Each topic's DEADLINE (both sides) and its reader's LIFESPAN must equal
 * the budget of the stage that reads it; its writer's LIFESPAN the end-to-end budget, so that the
 * writer's history keeps a record for as long as its turn may need it (observers that read late,
 * a restarted watchdog).
 */
std::vector<std::string> BudgetQosMismatches(const Budgets& budgets, const QosLibrary& qos);

/** The service that runs a stage of the path ("grounding_gate"); "" for stages without one. */
std::string ServiceOfStage(Stage stage);
/** The stage a service runs (schema_gate -> schema); STAGE_NONE for services off the path. */
Stage StageOfService(const std::string& service);
/** The furthest stage of the path among deployed services (STAGE_NONE if no gate): where a turn ends. */
Stage FurthestStage(const std::vector<std::string>& services);

}  // namespace groundcell
