// The evidence bundle of a run (docs/formats/bundle.md): the twelve artifacts of the grounding
// chapter, each its own file in the run's output folder, and bundle_index.json listing them with
// their SHA-256. Written from what the run already holds (its cases' records as they arrived,
// report.json, the suite, the asset library) after the receipt.
#pragma once

#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "run_case.hpp"

namespace groundcell::cli {

inline constexpr const char* kBundleIndex = "bundle_index.json";

/**
 * Writes every artifact and the index into `out_dir` (each file atomically; the index last, so an
 * index names only whole files). `report` is report.json as written; `assets` resolves bindings.
 */
void WriteBundle(const Suite& suite, const std::vector<CaseResult>& results, const nlohmann::ordered_json& report,
                 const AssetLibrary& assets, const std::string& out_dir);

/** The artifacts' names, in the chapter's order. */
const std::vector<std::string>& BundleArtifacts();

/** The file an artifact is written to in the run's output folder (NAME.json or NAME.jsonl). */
std::string BundleFile(const std::string& artifact);

}  // namespace groundcell::cli
