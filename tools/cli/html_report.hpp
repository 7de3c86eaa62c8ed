// report.html beside report.md: one self-contained page (inline CSS and SVG, thumbnails as data
// URIs, no script, no network) with the outcomes per class, the expected-by-actual outcome matrix,
// the latency per stage, the observation ages, perception per scene with overlay thumbnails, and
// per case the contract, lineage and evidence, linked to the bundle's files. docs/report-html.md.
#pragma once

#include <map>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "run_case.hpp"

namespace groundcell::cli {

/** Writes out_dir/report.html (atomically) from the run's cases and report.json as written. */
void WriteHtmlReport(const Suite& suite, const std::vector<CaseResult>& results, const nlohmann::ordered_json& report,
                     const std::string& out_dir);

/**
 * The latency samples of every stage, in ms: a record's publication after its parent's (the
 * proposer's after the client published the instruction or answer), and end_to_end: a turn's
 * instruction or answer to its verdict or projection.
 */
std::map<std::string, std::vector<double>> StageLatencies(const std::vector<CaseResult>& results);

}  // namespace groundcell::cli
