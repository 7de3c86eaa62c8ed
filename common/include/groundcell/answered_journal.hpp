// The inputs a service has answered, kept across its restarts (docs/architecture.md, "Restarts").
// A restarted service is handed the transient-local history of its inputs again, and a
// proposer restarted without its dialogues would read an answer differently: an input answered
// by an earlier run of the same service, in the same mesh, is never judged a second time (no
// second verdict, no false security event). The supervisor clears the journals when a mesh
// comes up; restarts keep them.
//
// File: <run_dir>/state/<service>.answered, a 16-byte header then 16-byte entries (record ID,
// wall-clock ns when it was answered), appended before the answer is published.
#pragma once

#include <cstdint>
#include <deque>
#include <string>
#include <unordered_set>

namespace groundcell {

class AnsweredJournal {
 public:
  /** What loading found, for the service's log. */
  struct Loaded {
    size_t entries = 0;   // answers kept (younger than the horizon)
    size_t expired = 0;   // older entries dropped
    std::string problem;  // a damaged file: what was wrong (the file was set aside), else empty
  };

  /** In memory only, for `horizon_ns`: nothing survives the process. */
  explicit AnsweredJournal(int64_t horizon_ns = 60'000'000'000) : horizon_ns_(horizon_ns) {}
  /**
   * Loads `path` (created if missing) keeping the entries of the last `horizon_ns`, and appends to
   * it. A damaged file is renamed to `path`.damaged and a new one started (`loaded().problem`
   * says why). Throws Error when the file cannot be created or written.
   */
  AnsweredJournal(std::string path, int64_t horizon_ns, int64_t now_wall_ns);
  ~AnsweredJournal();
  AnsweredJournal(const AnsweredJournal&) = delete;
  AnsweredJournal& operator=(const AnsweredJournal&) = delete;

  /** Whether `id` was answered (by this run or an earlier one of the same mesh). */
  bool Answered(uint64_t id) const { return ids_.count(id) != 0; }
  /**
   * Records `id` as answered at `now_wall_ns`: on disk before the caller publishes the answer, so
   * a kill between the two leaves the input unanswered (the watchdog closes its turn), never
   * answered twice. Returns false for an ID already recorded.
   */
  bool Record(uint64_t id, int64_t now_wall_ns);

  const Loaded& loaded() const { return loaded_; }
  /** Why the last append failed (disk full...): answers are then kept in memory only; empty when fine. */
  const std::string& write_problem() const { return write_problem_; }
  size_t size() const { return ids_.size(); }
  const std::string& path() const { return path_; }

 private:
  struct Entry {
    uint64_t id;
    int64_t at_wall_ns;
  };
  void Forget(int64_t now_wall_ns);
  void Rewrite();
  void OpenForAppend();

  std::string path_;
  int64_t horizon_ns_ = 0;
  int fd_ = -1;
  size_t on_disk_ = 0;  // entries in the file, live or not
  std::unordered_set<uint64_t> ids_;
  std::deque<Entry> order_;
  Loaded loaded_;
  std::string write_problem_;
};

}  // namespace groundcell
