// The report of `groundcell run`: report.json and report.md in the output directory (written
// atomically), from the replayed cases. docs/report.md says what each section means.
#pragma once

#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "run_case.hpp"

namespace groundcell::cli {

struct RunTotals {
  int pass = 0, fail = 0, incomplete = 0;
  std::string replay_hash;  // over every case's replay hash
  nlohmann::ordered_json report;  // report.json as written
};

/** Writes report.json and report.md for `results` into `out_dir`; returns the totals. */
RunTotals WriteRunReport(const Suite& suite, const std::vector<CaseResult>& results,
                         const std::vector<std::string>& services, Stage deployed, const std::string& out_dir);

}  // namespace groundcell::cli
