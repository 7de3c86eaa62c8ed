// The grounding_receipt of a run (docs/formats/receipt.md): the exact version tuple (the
// SHA-256 of every input and of every service binary), the stage of evidence, every case's replay
// hash and the suite's, and what the run did not exercise or measure. `groundcell verify` is its
// restore test: it rebuilds the tuple from the tree, names every element that differs, and
// otherwise reruns the suite and confirms the hashes.
#pragma once

#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "run_case.hpp"

namespace groundcell::cli {

inline constexpr const char* kReceiptFormat = "groundcell.grounding_receipt/1";
inline constexpr const char* kReceiptFile = "grounding_receipt.json";

/** One element of the version tuple. */
struct TupleElement {
  std::string kind;     // suite, scene, frame, cell, asset, skill, task, lexicon, qos, manifest, binary
  std::string name;     // what it is (a scene's name, "insert@1.2.0", "gc-schema_gate")
  std::string path;     // "root:REL" under the source root, "out:REL" under the run's output, else absolute
  std::string sha256;   // "" : missing
  std::string version;  // a skill's version ("" for the rest)
};

/** What a run was given: enough to rebuild its tuple and to run it again. */
struct RunInputs {
  std::string suite;                     // as given to `run`
  std::string cell;                      // the mesh's cell file
  std::string manifest;
  std::string qos_file;                  // "" : the default profiles
  std::vector<std::string> scene_dirs;   // every scene the suite names
  std::vector<std::string> frame_files;  // every frame the run gave perception (under the output)
  std::vector<std::string> services;     // this host's share (`--services`); empty: all
  bool insecure = false;
  std::string approver;
  double case_timeout_s = 0;
};

/** The tuple of `in` as the tree and the build are now; `out_dir` resolves "out:" paths. */
std::vector<TupleElement> BuildTuple(const RunInputs& in, const std::string& out_dir);

/** Writes out_dir/grounding_receipt.json (atomically). */
void WriteReceipt(const RunInputs& in, const Suite& suite, const std::vector<CaseResult>& results,
                  const std::string& suite_replay_hash, Stage deployed, const std::string& out_dir);

struct VerifyOptions {
  std::string receipt;
  std::string out_dir;  // where the rerun writes (default: a fresh directory beside the receipt)
  int domain = -1;      // -1: GROUNDCELL_DOMAIN or 0
  bool tuple_only = false;  // compare the tuple, do not rerun
};
/** 0: the tuple holds and the rerun gives every hash again; 3: incompatible; 1: hashes differ; 2: bad receipt. */
int Verify(const VerifyOptions& o);

}  // namespace groundcell::cli
