// The web approval console's logic (issue "Approval, simulated execution and independent
// evaluation", item 2), without HTTP and without DDS: who is signed in, what each open request
// shows, and the two deliberate steps of an approval (review, then confirm by typing the first
// four characters of the content hash), as on a teach pendant. The console refuses what a stale
// tab asks for (a request that expired, ended, was decided here already, or was superseded by a
// newer request of the same dialogue) before anything reaches the approval gate; the gate judges
// every decision again on its own (approval_core), so the console is a convenience, never the
// authority.
#pragma once

#include <cstdint>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "gc_records_fast.hpp"

namespace groundcell::console {

/**
 * The approvers' tokens, from the file the cell names (`approver_tokens:`): one line per approver,
 * `NAME sha256:HEX` (the SHA-256 of the token; the token itself is never stored), `#` comments.
 * Throws Error naming the file and line for a malformed line, a name the cell does not list in
 * `approvers:`, a name given twice, or a file others may write to.
 */
class ApproverTokens {
 public:
  static ApproverTokens Load(const std::string& file, const std::vector<std::string>& approvers);
  /** Whether `token` is `name`'s (compared in constant time). */
  bool Accepts(const std::string& name, const std::string& token) const;
  size_t size() const { return sha256_.size(); }

  /** The line `groundcell token` writes for `name` and `token`. */
  static std::string Line(const std::string& name, const std::string& token);

 private:
  std::map<std::string, std::string> sha256_;  // by approver
};

/** A fresh random token (hex of 16 random bytes), for a session, a review or an approver. */
std::string RandomToken();

/** Why the console refused an action. */
enum class Refusal {
  kNone,
  kNotSignedIn,
  kUnknownRequest,
  kExpired,      // the request's timeout passed
  kSuperseded,   // a newer request of the same dialogue, or the tab shows another hash
  kEnded,        // the approval gate ended it (audited)
  kDecided,      // a decision was already sent from this console
  kNoReview,     // confirm without the review step, or a review of another session or request
  kWrongConfirmation,
  kBadReason,    // a deny reason outside the closed list
};
/** Machine word of a refusal (the page shows it, tests read it). */
const char* RefusalName(Refusal r);
/** The HTTP status a refusal answers with. */
int RefusalStatus(Refusal r);

class WebConsoleBook {
 public:
  /** `console`: this console's name in its decisions (e.g. web-8470). */
  WebConsoleBook(std::string console, ApproverTokens tokens);

  // --- sign-in -------------------------------------------------------------------------------
  /** A new session for `name` when the token is theirs; nullopt otherwise. */
  std::optional<std::string> SignIn(const std::string& name, const std::string& token, int64_t now_wall_ns);
  void SignOut(const std::string& session);
  /** The approver signed in with `session`, while the session lasts (kSessionNs). */
  std::optional<std::string> Approver(const std::string& session, int64_t now_wall_ns) const;

  // --- what the mesh says --------------------------------------------------------------------
  /** A request the approval gate opened (a transient-local repeat is ignored). Returns whether it is new. */
  bool OnRequest(const groundcell::ApprovalRequest& r, int64_t now_wall_ns);
  /** What the approval gate made of a decision, or of a request nobody decided. */
  void OnAudit(const groundcell::ApprovalAudit& a);

  // --- the operator's actions ----------------------------------------------------------------
  struct Outcome {
    Refusal refusal = Refusal::kNone;
    std::string detail;          // what the page says when refused
    std::string review;          // Review: the token the confirm step must carry
    std::string approver;        // Approve/Deny: who decides
    std::optional<groundcell::ApprovalRequest> request;  // Approve/Deny: the request to decide
  };
  /** Step one of an approval: the operator has seen request `id` showing hash `shown_sha256`. */
  Outcome Review(const std::string& session, uint64_t id, const std::string& shown_sha256, int64_t now_wall_ns);
  /** Step two: the review token and the first four characters of the hash, typed. */
  Outcome Approve(const std::string& session, uint64_t id, const std::string& shown_sha256, const std::string& review,
                  const std::string& typed, int64_t now_wall_ns);
  /** A deny with a reason from DenyReasons(). */
  Outcome Deny(const std::string& session, uint64_t id, const std::string& shown_sha256, const std::string& reason,
               int64_t now_wall_ns);
  /** Records the decision the console published for `id` (after Approve or Deny succeeded). */
  void Decided(uint64_t id, uint64_t decision_id, const std::string& approver, Decision d, int64_t now_wall_ns);

  // --- what the pages show -------------------------------------------------------------------
  /** Every known request, newest first, each with its status (open | decided | ended | expired | superseded). */
  nlohmann::json Queue(int64_t now_wall_ns) const;
  /** One request in full, for its page; null when unknown. */
  nlohmann::json Request(uint64_t id, int64_t now_wall_ns) const;
  /** The audit trail as the approval gate published it, newest first. */
  nlohmann::json Audit() const;
  /** The picture file the request names, relative to the run directory ("" when it names none or an odd one). */
  std::string PicturePath(uint64_t id) const;
  std::string PictureSha256(uint64_t id) const;

  /** Changes (requests, audits, decisions) so far: the live queue sends an event at every change. */
  uint64_t version() const { return version_; }

  static constexpr int64_t kSessionNs = 12LL * 3600 * 1'000'000'000;
  static constexpr int kConfirmTries = 3;  // wrong confirmations before the review is void
  static constexpr size_t kKeptRequests = 500;

 private:
  struct Entry {
    groundcell::ApprovalRequest request;
    int64_t received_wall_ns = 0;
    std::optional<groundcell::ApprovalAudit> ended;  // the gate's audit that ended it
    uint64_t decision_id = 0;                        // a decision sent from here
    std::string decided_by;
    Decision decided = DECISION_NONE;
  };
  struct Review_ {
    std::string session;
    uint64_t request = 0;
    std::string sha256;
    int wrong = 0;
  };
  struct Session {
    std::string approver;
    int64_t since_wall_ns = 0;
  };
  /** Why `e` cannot be decided now, from a tab that shows `shown_sha256`. */
  std::pair<Refusal, std::string> Actionable(const Entry& e, const std::string& shown_sha256, int64_t now) const;
  /** The entry `session` may act on from a tab showing `shown_sha256`; nullptr with `o` saying why not. */
  const Entry* Admit(const std::string& session, uint64_t id, const std::string& shown_sha256, int64_t now_wall_ns,
                     Outcome& o) const;
  std::string Status(const Entry& e, int64_t now) const;
  nlohmann::json SummaryOf(const Entry& e, int64_t now) const;
  const Entry* Find(uint64_t id) const;

  std::string console_;
  ApproverTokens tokens_;
  std::map<std::string, Session> sessions_;
  std::map<uint64_t, Entry> requests_;
  std::map<std::string, uint64_t> newest_of_dialogue_;  // the newest request of each dialogue
  std::map<std::string, Review_> reviews_;             // by review token
  std::vector<groundcell::ApprovalAudit> audit_;
  uint64_t version_ = 0;
};

/** IDs and other integers past 2^53 as strings, so that a browser reads them exactly. */
nlohmann::json BrowserSafe(nlohmann::json j);

}  // namespace groundcell::console
