// A client of the running mesh: publishes instructions and answers, and collects every record
// of the pipeline that belongs to them (by root instruction ID). Used by `say` and `run`.
#pragma once

#include <condition_variable>
#include <map>
#include <set>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "groundcell/dds_security.hpp"
#include "groundcell/deadlines.hpp"
#include "groundcell/fastdds_bus.hpp"
#include "groundcell/signed_lineage.hpp"

namespace groundcell::cli {

/** One record of the pipeline as the client saw it. */
struct Observed {
  std::string topic;
  Stage stage = STAGE_NONE;  // the stage that published it
  uint64_t id = 0;
  uint64_t parent_id = 0;
  int64_t published_wall_ns = 0;
  int64_t received_wall_ns = 0;
  nlohmann::json record;
  std::string hash;  // canonical record hash
};

/**
 * One record as the client keeps it: its JSON view, canonical hash, IDs and the stage that
 * published it (`stage`, or for a verdict the one it names when `stage` is STAGE_NONE).
 */
Observed ObserveRecord(const std::string& topic, Stage stage, const idl::RecordTypeInfo& type, const void* sample,
                       int64_t received_wall_ns);
/** The stage of a topic the client watches (STAGE_NONE: the verdict's own); nullopt for the others. */
std::optional<Stage> WatchedStage(std::string_view topic);
/**
 * A case's replay hash: over the canonical hashes of its records of the stages it was judged on
 * (up to `terminal`, and the watchdog's), in a fixed order (by topic, then hash), since records of
 * different topics arrive in either order.
 */
std::string CaseReplayHash(const std::vector<Observed>& records, Stage terminal);

/** The outcome of one turn: the verdict, or the record of the furthest deployed stage. */
struct TurnResult {
  bool complete = false;        // a terminal record arrived
  std::string outcome;          // proposal | clarify | inspect | request_human | reject | passed
  std::string reason;           // reason code, "none" when passed
  Stage furthest = STAGE_NONE;  // furthest stage that produced a record
  std::optional<Observed> terminal;
  uint64_t said = 0;              // the instruction or answer that started the turn
  int64_t sent_wall_ns = 0;       // when the client published it
  std::vector<Observed> records;  // every record of the turn, in arrival order
  /**
   * Set when the mesh did not take the record at all: the transport refused the write because
   * its readers had not acknowledged the last instructions (qos/fastdds/groundcell.xml, the
   * instruction profile). The turn is then reject(overloaded) at the entry, with no record.
   */
  std::string refused;
};

class PipelineClient {
 public:
  /** `terminal_stage`: the furthest deployed gate, whose output ends a turn that passes it. */
  /** `security`: the identity it joins the mesh as (`cli` of the mesh's PKI; none: plain DDS). */
  PipelineClient(int domain, const std::string& qos_file, Stage terminal_stage, DdsIdentity security = {});
  ~PipelineClient();

  /**
   * Waits until the instruction and answer topics are matched with the reader of every deployed
   * service that reads them (`deployed`: the services of the mesh; empty: at least one), and the
   * result topics with writers. A record written before a reader matches reaches it only within
   * its lifespan (250 ms for instructions), so "one reader" is not ready.
   */
  bool WaitReady(double timeout_s, const std::vector<std::string>& deployed = {});
  /** After WaitReady returned false: which endpoints had not matched ("gc/instruction: 5 of 6 readers; ..."). */
  const std::string& Unmatched() const { return unmatched_; }
  /** Verdicts, projections and Sents seen that were not what their gate signed, and ignored (secure mesh). */
  uint64_t Forgeries() {
    std::lock_guard<std::mutex> lock(mu_);
    return dropped_;
  }

  /**
   * Publishes an instruction (turn 1 of `dialogue`); returns its ID. A write the transport
   * refuses (the mesh's entry is full) makes Await of that ID return reject(overloaded) at once.
   */
  uint64_t SendInstruction(const std::string& dialogue, const std::string& speaker, const std::string& text,
                           double said_at_s, const std::string& scene_ref = "");
  /** Waits until perception reads playback requests and publishes snapshots to us. */
  bool WaitForPerception(double timeout_s);
  /**
   * Asks perception to play a recording (frames manifest) for `session`; returns the request ID,
   * derived from the session, the recording's name and the faults (not from where the frames
   * happen to be cached, so replays from any directory give the same IDs). `take` > 1: the same
   * recording seen again for a later turn (a new observation, with its own ID).
   */
  uint64_t Play(const std::string& session, const std::string& recording, const std::string& frames_file, double age_s,
                double delay_s, uint32_t take = 1);
  /** Waits until every snapshot of playback `playback` has arrived; returns them in frame order (empty on timeout). */
  std::vector<groundcell::SceneSnapshot> AwaitScene(uint64_t playback, double timeout_s);
  /**
   * Publishes an answer to the open question of `dialogue` (rooted at `root`, whose instruction
   * named scene session `scene_ref`); returns its ID. Its parent is the last question of the
   * dialogue this client has seen, or `question` when it has seen none (a new process).
   */
  uint64_t SendAnswer(const std::string& dialogue, uint64_t root, uint32_t turn, const std::string& speaker,
                      const std::string& text, double said_at_s, const std::string& scene_ref = "",
                      uint64_t question = 0);
  /** Waits for the terminal record of the turn started by record `said` (instruction or answer). */
  TurnResult Await(uint64_t root, uint64_t said, double timeout_s, Stage terminal_stage = STAGE_NONE);
  /** Every record of a root seen so far. */
  std::vector<Observed> RecordsOf(uint64_t root);
  /**
   * The records of `root` of the stages a case is judged on (up to `terminal`, and the
   * watchdog's), once every one of them has its parent among them or in `said` (the instruction
   * and answers): records of different topics arrive in either order, so one is waited for (at
   * most 2 s) rather than missed. What CaseReplayHash hashes.
   */
  std::vector<Observed> JudgedRecords(uint64_t root, const std::set<uint64_t>& said, Stage terminal);
  /**
   * Waits for a heartbeat of `service` received after `since_wall_ns` (a RUNNING one, from a
   * process that is not `not_pid`, when that is nonzero); returns when it arrived (wall ns).
   */
  std::optional<int64_t> AwaitHeartbeat(const std::string& service, int64_t since_wall_ns, double timeout_s,
                                        uint32_t not_pid = 0);

 private:
  void OnRecord(const std::string& topic, Stage stage, const idl::RecordTypeInfo& type, const void* sample);

  Stage terminal_stage_;
  LineageAuthority said_by_;  // signs what it says as its identity (plain: unsigned)
  int entry_window_;  // the instruction writer's limit of unacknowledged records (its QoS profile)
  std::unique_ptr<FastDdsBus> bus_;
  /** On a secure mesh, why a verdict, projection or Sent is not what its gate signed ("" when it is). */
  std::string Unsigned(const std::string& topic, const void* sample) const;
  uint64_t dropped_ = 0;  // records Unsigned refused (under mu_)
  Writer<groundcell::Instruction> instructions_;
  Writer<groundcell::ClarificationAnswer> answers_;
  Writer<groundcell::PlaybackRequest> playback_;
  std::vector<Subscription> subs_;  // one per watched topic, in WatchedTopics() order
  Subscription scene_sub_;
  std::string unmatched_;   // WaitReady's last account
  std::mutex heartbeat_mu_;  // before mu_, never while holding it
  std::map<std::string, Subscription> heartbeat_subs_;  // per service, made by its first AwaitHeartbeat
  struct Beat {
    uint32_t pid = 0;
    int64_t received_wall_ns = 0;
  };
  std::map<std::string, std::vector<Beat>> beats_;  // per service, the last few
  std::mutex mu_;
  std::condition_variable cv_;
  std::map<uint64_t, std::vector<Observed>> by_root_;
  std::map<uint64_t, int64_t> sent_at_;
  std::set<uint64_t> refused_;  // instructions and answers the transport refused
  std::map<uint64_t, std::map<uint32_t, groundcell::SceneSnapshot>> scenes_;  // playback -> frames
};


}  // namespace groundcell::cli
