#include "web_console_core.hpp"

#include <openssl/crypto.h>
#include <openssl/rand.h>
#include <sys/stat.h>

#include <algorithm>
#include <cctype>
#include <fstream>
#include <regex>
#include <set>
#include <sstream>

#include "console_core.hpp"
#include "groundcell/error.hpp"
#include "groundcell/hashing.hpp"

namespace groundcell::console {

namespace {

bool IsHex64(const std::string& s) {
  return s.size() == 64 && std::all_of(s.begin(), s.end(), [](char c) { return std::isxdigit(c) && !std::isupper(c); });
}

std::string Lower(std::string s) {
  for (char& c : s) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return s;
}

std::string Trim(const std::string& s) {
  const auto b = s.find_first_not_of(" \t\r\n");
  if (b == std::string::npos) return "";
  return s.substr(b, s.find_last_not_of(" \t\r\n") - b + 1);
}

}  // namespace

ApproverTokens ApproverTokens::Load(const std::string& file, const std::vector<std::string>& approvers) {
  struct stat st {};
  if (::stat(file.c_str(), &st) != 0) {
    throw Error(file + ": no approver token file (make one with `groundcell token NAME`)");
  }
  if ((st.st_mode & (S_IWGRP | S_IWOTH)) != 0) {
    throw Error(file + ": the approver token file may be written by others (chmod go-w " + file + ")");
  }
  std::ifstream in(file);
  if (!in) throw Error(file + ": cannot read the approver token file");
  const std::set<std::string> known(approvers.begin(), approvers.end());
  ApproverTokens t;
  std::string line;
  int n = 0;
  while (std::getline(in, line)) {
    ++n;
    const std::string s = Trim(line);
    if (s.empty() || s[0] == '#') continue;
    std::istringstream words(s);
    std::string name, hash, extra;
    words >> name >> hash >> extra;
    const std::string where = file + ":" + std::to_string(n) + ": ";
    if (hash.rfind("sha256:", 0) != 0 || !IsHex64(hash.substr(7)) || !extra.empty()) {
      throw Error(where + "expected `NAME sha256:<64 lower-case hex digits>`");
    }
    if (known.count(name) == 0) throw Error(where + "'" + name + "' is not one of the cell's approvers");
    if (!t.sha256_.emplace(name, hash.substr(7)).second) throw Error(where + "'" + name + "' has a token already");
  }
  return t;
}

bool ApproverTokens::Accepts(const std::string& name, const std::string& token) const {
  const auto it = sha256_.find(name);
  const std::string given = Sha256Hex(token);
  if (it == sha256_.end() || token.empty()) return false;
  return CRYPTO_memcmp(it->second.data(), given.data(), given.size()) == 0;
}

std::string ApproverTokens::Line(const std::string& name, const std::string& token) {
  return name + " sha256:" + Sha256Hex(token);
}

std::string RandomToken() {
  unsigned char b[16];
  if (RAND_bytes(b, sizeof b) != 1) throw Error("the system's random source failed");
  static const char* hex = "0123456789abcdef";
  std::string s;
  for (unsigned char c : b) {
    s += hex[c >> 4];
    s += hex[c & 15];
  }
  return s;
}

const char* RefusalName(Refusal r) {
  switch (r) {
    case Refusal::kNone: return "none";
    case Refusal::kNotSignedIn: return "not_signed_in";
    case Refusal::kUnknownRequest: return "unknown_request";
    case Refusal::kExpired: return "expired";
    case Refusal::kSuperseded: return "superseded";
    case Refusal::kEnded: return "ended";
    case Refusal::kDecided: return "decided";
    case Refusal::kNoReview: return "no_review";
    case Refusal::kWrongConfirmation: return "wrong_confirmation";
    case Refusal::kBadReason: return "bad_reason";
  }
  return "invalid";
}

int RefusalStatus(Refusal r) {
  switch (r) {
    case Refusal::kNone: return 200;
    case Refusal::kNotSignedIn: return 401;
    case Refusal::kUnknownRequest: return 404;
    case Refusal::kWrongConfirmation:
    case Refusal::kBadReason:
    case Refusal::kNoReview: return 400;
    default: return 409;  // the request is no longer what the tab shows
  }
}

WebConsoleBook::WebConsoleBook(std::string console, ApproverTokens tokens)
    : console_(std::move(console)), tokens_(std::move(tokens)) {}

std::optional<std::string> WebConsoleBook::SignIn(const std::string& name, const std::string& token,
                                                  int64_t now_wall_ns) {
  if (!tokens_.Accepts(name, token)) return std::nullopt;
  const std::string s = RandomToken() + RandomToken();
  sessions_[s] = {name, now_wall_ns};
  return s;
}

void WebConsoleBook::SignOut(const std::string& session) {
  sessions_.erase(session);
  for (auto it = reviews_.begin(); it != reviews_.end();) {
    it = it->second.session == session ? reviews_.erase(it) : std::next(it);
  }
}

std::optional<std::string> WebConsoleBook::Approver(const std::string& session, int64_t now_wall_ns) const {
  const auto it = sessions_.find(session);
  if (it == sessions_.end() || now_wall_ns - it->second.since_wall_ns > kSessionNs) return std::nullopt;
  return it->second.approver;
}

bool WebConsoleBook::OnRequest(const groundcell::ApprovalRequest& r, int64_t now_wall_ns) {
  if (requests_.count(r.id()) != 0) return false;
  Entry e;
  e.request = r;
  e.received_wall_ns = now_wall_ns;
  const std::string dialogue = r.prov().dialogue().to_string();
  auto& newest = newest_of_dialogue_[dialogue];
  const Entry* was = Find(newest);
  if (was == nullptr || was->request.prov().published_wall_ns() <= r.prov().published_wall_ns()) newest = r.id();
  requests_.emplace(r.id(), std::move(e));
  while (requests_.size() > kKeptRequests) {  // forget the oldest (IDs are not ordered in time)
    auto oldest = requests_.begin();
    for (auto it = requests_.begin(); it != requests_.end(); ++it) {
      if (it->second.received_wall_ns < oldest->second.received_wall_ns) oldest = it;
    }
    requests_.erase(oldest);
  }
  ++version_;
  return true;
}

void WebConsoleBook::OnAudit(const groundcell::ApprovalAudit& a) {
  for (const auto& seen : audit_) {
    if (seen.id() == a.id()) return;  // a transient-local repeat
  }
  audit_.push_back(a);
  if (audit_.size() > kKeptRequests * 4) audit_.erase(audit_.begin());
  const auto it = requests_.find(a.request_id());
  // the audit that ends a request is its first that is not about a decision after the end
  if (it != requests_.end() && !it->second.ended && a.outcome() != APPROVAL_OUTCOME_ALREADY_ENDED) {
    it->second.ended = a;
  }
  ++version_;
}

const WebConsoleBook::Entry* WebConsoleBook::Find(uint64_t id) const {
  const auto it = requests_.find(id);
  return it == requests_.end() ? nullptr : &it->second;
}

std::string WebConsoleBook::Status(const Entry& e, int64_t now) const {
  if (e.ended) return "ended";
  if (e.decision_id != 0) return "decided";
  if (now >= e.request.expires_wall_ns()) return "expired";
  const auto newest = newest_of_dialogue_.find(e.request.prov().dialogue().to_string());
  if (newest != newest_of_dialogue_.end() && newest->second != e.request.id()) return "superseded";
  return "open";
}

std::pair<Refusal, std::string> WebConsoleBook::Actionable(const Entry& e, const std::string& shown_sha256,
                                                           int64_t now) const {
  const std::string status = Status(e, now);
  if (status == "ended") {
    return {Refusal::kEnded, "the approval gate ended this request: " +
                                 std::string(idl::ToString(e.ended->outcome())) +
                                 (e.ended->approver().size() ? " (" + e.ended->approver().to_string() + ")" : "")};
  }
  if (status == "decided") return {Refusal::kDecided, "decided already from this console by " + e.decided_by};
  if (status == "expired") return {Refusal::kExpired, "the request's approval timeout has passed"};
  if (status == "superseded") return {Refusal::kSuperseded, "a newer request of the same dialogue replaced it"};
  if (shown_sha256 != e.request.content_sha256().to_string()) {
    return {Refusal::kSuperseded, "this tab shows another content hash than the request's; reload it"};
  }
  return {Refusal::kNone, ""};
}

const WebConsoleBook::Entry* WebConsoleBook::Admit(const std::string& session, uint64_t id,
                                                   const std::string& shown_sha256, int64_t now_wall_ns,
                                                   Outcome& o) const {
  const auto approver = Approver(session, now_wall_ns);
  if (!approver) {
    o = {Refusal::kNotSignedIn, "sign in first", "", "", std::nullopt};
    return nullptr;
  }
  const Entry* e = Find(id);
  if (e == nullptr) {
    o = {Refusal::kUnknownRequest, "no such request", "", "", std::nullopt};
    return nullptr;
  }
  std::tie(o.refusal, o.detail) = Actionable(*e, shown_sha256, now_wall_ns);
  if (o.refusal != Refusal::kNone) return nullptr;
  o.approver = *approver;
  return e;
}

WebConsoleBook::Outcome WebConsoleBook::Review(const std::string& session, uint64_t id,
                                               const std::string& shown_sha256, int64_t now_wall_ns) {
  Outcome o;
  const Entry* e = Admit(session, id, shown_sha256, now_wall_ns, o);
  if (e == nullptr) return o;
  for (auto it = reviews_.begin(); it != reviews_.end();) {  // one open review per session and request
    it = it->second.session == session && it->second.request == id ? reviews_.erase(it) : std::next(it);
  }
  o.review = RandomToken();
  reviews_[o.review] = {session, id, shown_sha256, 0};
  return o;
}

WebConsoleBook::Outcome WebConsoleBook::Approve(const std::string& session, uint64_t id,
                                                const std::string& shown_sha256, const std::string& review,
                                                const std::string& typed, int64_t now_wall_ns) {
  Outcome o;
  const Entry* e = Admit(session, id, shown_sha256, now_wall_ns, o);
  if (e == nullptr) return o;
  const auto r = reviews_.find(review);
  if (r == reviews_.end() || r->second.session != session || r->second.request != id ||
      r->second.sha256 != shown_sha256) {
    return {Refusal::kNoReview, "review the request first, then confirm", "", "", std::nullopt};
  }
  if (Lower(Trim(typed)) != shown_sha256.substr(0, 4)) {
    if (++r->second.wrong >= kConfirmTries) {
      reviews_.erase(r);
      return {Refusal::kWrongConfirmation,
              "the characters typed are not the start of the hash; the review is void after " +
                  std::to_string(kConfirmTries) + " tries, review again",
              "", "", std::nullopt};
    }
    return {Refusal::kWrongConfirmation, "the characters typed are not the first four of the content hash", "", "",
            std::nullopt};
  }
  reviews_.erase(r);
  o.request = e->request;
  return o;
}

WebConsoleBook::Outcome WebConsoleBook::Deny(const std::string& session, uint64_t id,
                                             const std::string& shown_sha256, const std::string& reason,
                                             int64_t now_wall_ns) {
  const auto& reasons = DenyReasons();
  Outcome o;
  const Entry* e = Admit(session, id, shown_sha256, now_wall_ns, o);
  if (e == nullptr) return o;
  if (std::find(reasons.begin(), reasons.end(), reason) == reasons.end()) {
    return {Refusal::kBadReason, "choose a reason from the list", "", "", std::nullopt};
  }
  o.request = e->request;
  return o;
}

void WebConsoleBook::Decided(uint64_t id, uint64_t decision_id, const std::string& approver, Decision d,
                             int64_t /*now_wall_ns*/) {
  const auto it = requests_.find(id);
  if (it == requests_.end()) return;
  it->second.decision_id = decision_id;
  it->second.decided_by = approver;
  it->second.decided = d;
  for (auto r = reviews_.begin(); r != reviews_.end();) {  // no review of it can be confirmed now
    r = r->second.request == id ? reviews_.erase(r) : std::next(r);
  }
  ++version_;
}

nlohmann::json WebConsoleBook::SummaryOf(const Entry& e, int64_t now) const {
  const auto& r = e.request;
  nlohmann::json j{{"id", std::to_string(r.id())},
                   {"dialogue", r.prov().dialogue().to_string()},
                   {"instruction", r.instruction_text().to_string()},
                   {"speaker", r.speaker().to_string()},
                   {"summary", r.summary().to_string()},
                   {"sha256", r.content_sha256().to_string()},
                   {"opened_ms", r.prov().published_wall_ns() / 1'000'000},
                   {"expires_ms", r.expires_wall_ns() / 1'000'000},
                   {"status", Status(e, now)}};
  if (e.decision_id != 0) {
    j["decided_here"] = {{"by", e.decided_by},
                         {"decision", e.decided == DECISION_APPROVE ? "approve" : "deny"},
                         {"decision_id", std::to_string(e.decision_id)}};
  }
  if (e.ended) {
    j["ended"] = {{"outcome", std::string(idl::ToString(e.ended->outcome()))},
                  {"approver", e.ended->approver().to_string()},
                  {"console", e.ended->console().to_string()},
                  {"reason", std::string(idl::ToString(e.ended->reason()))},
                  {"detail", e.ended->detail().to_string()}};
  }
  return j;
}

nlohmann::json WebConsoleBook::Queue(int64_t now_wall_ns) const {
  std::vector<const Entry*> all;
  for (const auto& [id, e] : requests_) all.push_back(&e);
  std::sort(all.begin(), all.end(), [](const Entry* a, const Entry* b) {
    return a->request.prov().published_wall_ns() > b->request.prov().published_wall_ns();
  });
  nlohmann::json out = nlohmann::json::array();
  for (const Entry* e : all) out.push_back(SummaryOf(*e, now_wall_ns));
  return out;
}

nlohmann::json WebConsoleBook::Request(uint64_t id, int64_t now_wall_ns) const {
  const Entry* e = Find(id);
  if (e == nullptr) return nullptr;
  nlohmann::json j = SummaryOf(*e, now_wall_ns);
  nlohmann::json full = BrowserSafe(idl::ToJson(e->request));
  for (const char* k : {"contract_sha256", "intent", "bindings", "goals", "prohibitions", "skills", "precontact_pose",
                        "axis_alignment_error_deg", "path_length_rad", "path_waypoints", "min_clearance_m",
                        "contact_skill", "max_force_n", "oldest_evidence_age_ns", "picture_note", "picture_sha256",
                        "timeout_s", "lineage"}) {
    j[k] = full.at(k);
  }
  j["has_picture"] = !PicturePath(id).empty();
  return j;
}

nlohmann::json WebConsoleBook::Audit() const {
  nlohmann::json out = nlohmann::json::array();
  for (auto it = audit_.rbegin(); it != audit_.rend(); ++it) {
    const auto& a = *it;
    const Entry* e = Find(a.request_id());
    out.push_back({{"id", std::to_string(a.id())},
                   {"request_id", std::to_string(a.request_id())},
                   {"decision_id", std::to_string(a.decision_id())},
                   {"instruction", e != nullptr ? e->request.instruction_text().to_string() : ""},
                   {"console", a.console().to_string()},
                   {"approver", a.approver().to_string()},
                   {"decision", std::string(idl::ToString(a.decision()))},
                   {"decision_sha256", a.decision_sha256().to_string()},
                   {"request_sha256", a.request_sha256().to_string()},
                   {"outcome", std::string(idl::ToString(a.outcome()))},
                   {"reason", std::string(idl::ToString(a.reason()))},
                   {"decided_ms", a.decided_wall_ns() / 1'000'000},
                   {"open_ms", a.open_ns() / 1'000'000},
                   {"detail", a.detail().to_string()}});
  }
  return out;
}

std::string WebConsoleBook::PicturePath(uint64_t id) const {
  const Entry* e = Find(id);
  if (e == nullptr) return "";
  static const std::regex kPicture("approvals/[0-9a-f]{16}\\.png");  // as the approval gate names them
  const std::string p = e->request.picture().to_string();
  return std::regex_match(p, kPicture) ? p : "";
}

std::string WebConsoleBook::PictureSha256(uint64_t id) const {
  const Entry* e = Find(id);
  return e == nullptr ? "" : e->request.picture_sha256().to_string();
}

nlohmann::json BrowserSafe(nlohmann::json j) {
  constexpr uint64_t kExact = 1ULL << 53;
  if (j.is_number_unsigned()) {
    if (j.get<uint64_t>() >= kExact) return std::to_string(j.get<uint64_t>());
  } else if (j.is_number_integer()) {
    const int64_t v = j.get<int64_t>();
    if (v >= static_cast<int64_t>(kExact) || v <= -static_cast<int64_t>(kExact)) return std::to_string(v);
  } else if (j.is_object() || j.is_array()) {
    for (auto& v : j) v = BrowserSafe(std::move(v));
  }
  return j;
}

}  // namespace groundcell::console
