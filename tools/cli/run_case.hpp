// What `groundcell run` knows of each case once it has been replayed, shared by the run itself,
// the checks of its outcome (case_check) and the report (run_report).
#pragma once

#include <map>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "gc_records_fast.hpp"
#include "groundcell/frames_manifest.hpp"
#include "pipeline_client.hpp"
#include "projection_report.hpp"
#include "render.hpp"
#include "scripted_console.hpp"
#include "score.hpp"
#include "suite.hpp"

namespace groundcell::cli {

/** A case's fault as it was injected: the fault_injection record of the grounding chapter. */
struct FaultRecord {
  CaseFault spec;
  bool injected = false;
  std::string note;                   // why not, or what went differently
  int pid = 0;                        // the process it went to
  double injected_ms = 0;             // when, from the instruction being said (negative: before it)
  double ended_ms = 0;                // when it ended (stop: continued; kill, delay: when injected / cleared)
  std::optional<double> recovery_ms;  // from its end until the service beat again from a running process
  int restarts = 0;                   // restarts of the service the supervisor counted meanwhile
};

/** A scene of the suite, loaded and rendered (or listed) once for every case that uses it. */
struct SuiteScene {
  render::LoadedScene loaded;
  FramesManifest frames;
};

struct CaseResult {
  const SuiteCase* c = nullptr;
  std::vector<TurnResult> turns;
  std::string status;  // pass | fail | incomplete
  std::vector<std::string> why;
  std::string contract;  // typed-contract hash of the last intent
  std::string replay;    // replay hash over the case's records
  Stage furthest = STAGE_NONE;
  const SuiteScene* scene = nullptr;
  std::vector<groundcell::SceneSnapshot> snapshots;  // what perception published for the case
  std::vector<render::PerceptionScores> scores;      // per snapshot, when the scene has truth
  std::string score_note;
  ProjectionFacts projection;        // the proposal and projection against the truth
  std::vector<std::string> skills;   // the proposed chain, name@version
  nlohmann::json projected;          // the geometry gate's record, when there is one
  std::optional<ExecutionDelta> executed_delta;  // the executed TCP path against the planned one
  std::optional<FaultRecord> fault;  // what the case injected, and what came of it
  std::vector<console::ScriptedConsole::Acted> approvals;  // what the scripted console did with its requests
  std::vector<Observed> records;  // every record of the case, as the run saw them when it moved on
};

/** Perceived instance label -> truth object id, from the scorer's matching of every frame. */
std::map<std::string, std::string> TruthNames(const CaseResult& cr);

}  // namespace groundcell::cli
