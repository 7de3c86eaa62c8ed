// How `groundcell run` judges a case: the stage a reason belongs to, the stage an expectation
// needs deployed, the outcome against the expectation, and perception against the truth.
#pragma once

#include <map>
#include <string>
#include <vector>

#include "run_case.hpp"

namespace groundcell::cli {

/** The stage whose gate decides a reason code (STAGE_NONE: not a known reason). */
Stage StageOfReason(const std::string& reason);
/** The stage an expectation needs deployed to be decidable. */
Stage NeededStage(const Expectation& e);
/** Checks an outcome against an expectation; returns the mismatches. `names`: perceived label -> truth id. */
std::vector<std::string> Check(const Expectation& e, const TurnResult& r,
                               const std::map<std::string, std::string>& names);
/**
 * Scores what perception published for a case against the truth its frames were rendered from
 * (render/score.hpp): per frame, the snapshot and its out-of-band label image against the truth
 * image. Empty when the scene has no truth (a real recording) or a frame lacks its truth image.
 */
std::vector<render::PerceptionScores> ScoreCase(const CaseResult& cr, std::string* note);

}  // namespace groundcell::cli
