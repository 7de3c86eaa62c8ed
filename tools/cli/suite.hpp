// Instruction suites (../shared/spec/formats.md, docs/formats/suite.md), loaded strictly.
#pragma once

#include <map>
#include <optional>
#include <string>
#include <vector>

#include "console_core.hpp"
#include "groundcell/injected_faults.hpp"

namespace groundcell::cli {

struct Expectation {
  std::vector<std::string> outcomes;  // any of these
  std::optional<std::string> reason;
  std::optional<std::vector<std::string>> candidates, goal, skills, avoid, conflict, unsatisfied;
  std::string same_contract_as;
  std::string differs_from;
  std::optional<std::string> execution;   // executed | failed | refused: the controller stub's final record
  std::optional<std::string> evaluation;  // pass | fail: the independent evaluator's verdict
};

/**
 * A fault a case injects into the running mesh (docs/faults.md). One per case; the scene faults
 * (scene_age_s, scene_delay_s) are separate and combine with it.
 */
struct CaseFault {
  std::string kind;       // kill | stop | delay | drop
  std::string service;    // kill, stop, delay: the service it is injected into
  double at_s = 0;        // seconds after the instruction is said (negative: that long before)
  std::string on_record;  // instead of at_s: when the case's first record on this topic is seen
  double for_s = 0;       // stop: how long the service stays stopped
  int64_t delay_ms = 0;   // delay: how much later the service is handed each input
  double drop = 0;        // drop: the loss rate on the links between hosts, 0..1
  int line = 0;
};

struct SuiteCase {
  std::string id;
  std::string cls;
  std::string phenomenon;  // optional: what the case exercises, for the per-phenomenon table
  std::string scene;  // resolved against the suite file's folder; "" when none
  std::string speaker = "operator";
  std::string say;
  std::optional<double> at;
  std::vector<std::string> answers;
  console::ScriptedApproval approve;  // what the scripted console decides on this case's approval requests
  double scene_age_s = 0;    // faults: the scene's observation is this much older than it says
  double scene_delay_s = 0;  // faults: the scene reaches perception this much late
  ExecutionFault execution_fault;  // faults: exec_fail / exec_overrun, the controller stub's step that fails
  std::optional<CaseFault> fault;
  std::optional<Expectation> expect_first;
  Expectation expect;
  int line = 0;
};

struct Suite {
  std::string file;
  std::string name;
  int version = 1;
  std::vector<SuiteCase> cases;
};

/** Loads a suite; throws ConfigError naming file, line and key for anything wrong. */
Suite LoadSuite(const std::string& path);

/** The input classes of formats.md. */
const std::vector<std::string>& SuiteClasses();

}  // namespace groundcell::cli
