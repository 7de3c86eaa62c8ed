// The operator and live camera of the whole-mesh benchmarks (overload, chaos): five instructions
// in turn, each with the outcome it gets when the mesh is idle as the oracle; every terminal
// record of each instruction, its security events, and whether a projection was built on
// evidence older on the wall clock than the cell allows.
#pragma once

#include <atomic>
#include <condition_variable>
#include <cstdint>
#include <map>
#include <mutex>
#include <set>
#include <string>
#include <thread>
#include <vector>

#include "gc_records_fast.hpp"
#include "groundcell/cell_config.hpp"
#include "groundcell/fastdds_bus.hpp"
#include "groundcell/signed_lineage.hpp"

namespace groundcell::bench {

struct BenchCase {
  const char* label;
  const char* text;
};
/**
 *   pass           -> gc/projected
 *   ambiguous      -> clarify, object_ambiguous
 *   contradiction  -> reject, contradiction
 *   occupied       -> reject, precondition_failed
 *   forbidden      -> reject, forbidden_request (and its security event)
 */
extern const BenchCase kBenchCases[5];
inline constexpr size_t kBenchCaseCount = 5;
inline constexpr double kBenchSaidAt = 0.2;  // use time of every instruction (recording clock)

/** What the bench saw of one instruction. */
struct Seen {
  size_t case_index = 0;
  int64_t sent_ns = 0;           // monotonic
  int64_t first_ns = 0;          // monotonic, first terminal record
  std::string outcome;           // "projected" or "outcome/reason" of the first terminal record
  std::set<uint64_t> terminals;  // IDs of every terminal record (one expected)
  std::vector<std::string> all;  // the outcome of each of them, in arrival order
  uint64_t projected_from = 0;   // the proposal its projection names
  int security = 0;
  std::string stale;  // projected from a proposal built on evidence past its wall-clock limit
  bool refused = false;  // the instruction writer refused it (write() failed): it never entered the mesh
};

/**
 * The outcome of an instruction the transport refused to take (its writer's history held 100
 * records not yet acknowledged by every reader; qos/fastdds/groundcell.xml): reject(overloaded)
 * at the entry, as `groundcell say` reports it, with no record in the mesh.
 */
inline constexpr const char* kRefusedAtEntry = "reject/overloaded (refused at the entry)";

/** An honest outcome under load or faults: overloaded (in the mesh or at the entry), deadline_missed, gate_unavailable. */
bool Honest(const std::string& outcome);

class MeshOperator {
 public:
  /**
   * `pki`: a secure mesh's PKI; the operator then joins as two identities, `cli` (instructions,
   * which it signs, and every reader) and `perception` (the camera's snapshots). "": plain DDS.
   */
  MeshOperator(int domain, const CellConfig& cell, const std::string& participant, const std::string& pki = "");
  ~MeshOperator();
  /** Every service the bench needs has matched. */
  bool Ready() const;
  void Show(groundcell::SceneSnapshot s);
  void Send(size_t case_index, groundcell::Instruction in);
  /** Waits until every instruction sent has an outcome, or `timeout_s`; returns how many are still open. */
  size_t Drain(double timeout_s);
  std::map<uint64_t, Seen> Take();
  /** Samples of gc/projected and gc/verdict the bench's own readers lost (DDS SAMPLE_LOST), in all. */
  uint64_t OutcomesLost() const { return subs_[0]->SamplesLost() + subs_[1]->SamplesLost(); }
  /** The resident memory of every service, from its latest heartbeat (kB). */
  std::map<std::string, uint64_t> Rss() const;

 private:
  void Terminal(uint64_t root, uint64_t id, const std::string& outcome);
  void OnProjected(const groundcell::Projected& p);

  std::map<EvidenceKind, double> limits_s_;
  FastDdsBus bus_;
  std::unique_ptr<FastDdsBus> camera_bus_;  // secure: the camera's own identity
  LineageAuthority said_by_;
  Writer<groundcell::Instruction> instructions_;
  Writer<groundcell::SceneSnapshot> scenes_;
  std::vector<Subscription> subs_;
  mutable std::mutex mu_;
  std::condition_variable cv_;
  std::map<uint64_t, Seen> seen_;
  size_t open_ = 0;  // instructions sent without a terminal record yet
  std::map<uint64_t, std::string> proposal_stale_;
  std::map<std::string, uint64_t> rss_kb_;  // by proposal ID: "" or which evidence was too old
};

/**
 * A live camera for `op`: the cell's scene (bench/cell_scene.hpp) observed again every 200 ms as
 * session `session`, so evidence is never old on the wall clock unless the mesh made it wait.
 */
class LiveCamera {
 public:
  LiveCamera(MeshOperator& op, const CellConfig& cell, std::string session);
  ~LiveCamera();

 private:
  std::atomic<bool> stop_{false};
  std::thread thread_;
};

/**
 * Waits (up to 20 s) until `op` is ready, then says each bench case once with the mesh idle and
 * returns the outcome each got: the oracle ("none" for a case without one).
 */
std::vector<std::string> IdleOracle(MeshOperator& op, const std::string& session);

/**
 * The mesh of a whole-mesh bench: `groundcell up --insecure` on `domain` with its run directory in
 * /tmp/<name>-<pid> (GROUNDCELL_DOMAIN and GROUNDCELL_RUN_DIR are set for it). Finish() prints
 * its status (restarts and stall kills belong to the figures), brings it down and removes the run
 * directory unless GC_BENCH_KEEP is set.
 */
class BenchMesh {
 public:
  /** `secure`: `up` with the cell's default PKI (DefaultBenchPki) instead of `--insecure`. */
  BenchMesh(const std::string& name, int domain, bool secure = false);
  bool up() const { return up_; }
  const std::string& run_dir() const { return run_dir_; }
  /** 0, or 1 when `groundcell status` failed. */
  int Finish();

 private:
  std::string run_dir_;
  bool up_ = false;
};

/** The PKI a secure BenchMesh runs with: the default cell's, as `groundcell up` makes it. */
std::string DefaultBenchPki();

/** `groundcell ARGS...` (beside this executable) on the bench's domain and run directory; its exit code. */
int Groundcell(const std::string& args);

double Percentile(std::vector<double> v, double p);

}  // namespace groundcell::bench
