#include "language_proposer_node.hpp"

#include "gc_records_fast.hpp"
#include "groundcell/clock.hpp"
#include "groundcell/deadlines.hpp"
#include "groundcell/service_cell.hpp"
#include "groundcell/hashing.hpp"
#include "groundcell/ids.hpp"
#include "groundcell/provenance.hpp"
#include "groundcell/signed_lineage.hpp"
#include "groundcell/spans.hpp"

namespace groundcell::proposer {

namespace {

constexpr size_t kMaxDialogues = 10000;
/**
 * Dialogues and questions are forgotten this long after they began (an answer later than that is
 * NO_OPEN_QUESTION, said as such), and at most kMaxDialogues are kept: memory stays flat under
 * any rate of new dialogues.
 */
constexpr int64_t kDialogueHorizonNs = 120'000'000'000;
constexpr int64_t kAnswerWaitNs = 500'000'000;

/** The text as said, or a problem that makes it unreadable (cut at a NUL, longer than the bound). */
std::optional<ParseOutput> Truncated(std::string_view text, uint32_t text_bytes) {
  if (text_bytes > lexicon::kMaxTextBytes) {
    ParseOutput out;
    out.status = PARSE_STATUS_TOO_LONG;
    out.note = "the instruction is " + std::to_string(text_bytes) + " bytes; at most 4096 are read";
    return out;
  }
  if (text.size() != text_bytes) {
    ParseOutput out;
    out.status = PARSE_STATUS_NOT_TEXT;
    out.note = "the instruction contains a NUL byte";
    return out;
  }
  return std::nullopt;
}

}  // namespace

LanguageProposer::LanguageProposer(ServiceContext& ctx)
    : ctx_(ctx),
      lex_(lexicon::LoadLexicon(ctx.Param("lexicon", lexicon::DefaultLexiconFile()))),
      budgets_(ServiceCell(ctx).budgets),
      out_(ctx.AdvertiseAnswers(topics::kCandidate)) {
  versions_.parser(kParserVersion);
  versions_.lexicon(lex_.sha256.substr(0, 40));
  subs_.push_back(ctx.Subscribe(topics::kInstruction, [this](const groundcell::Instruction& in, const SampleInfo&) {
    if (ctx_.FirstSight(in.id(), in.prov().published_wall_ns())) OnInstruction(in);
  }));
  subs_.push_back(ctx.Subscribe(topics::kAnswer, [this](const groundcell::ClarificationAnswer& a, const SampleInfo&) {
    if (ctx_.FirstSight(a.id(), a.prov().published_wall_ns())) OnAnswer(a, false);
  }));
  subs_.push_back(
      ctx.Subscribe(topics::kVerdict, [this](const groundcell::GateVerdict& v, const SampleInfo&) { OnVerdict(v); }));
  ctx.log().info("lexicon {} {} sha256 {}", lex_.name, lex_.version, lex_.sha256);
}

LanguageProposer::Dialogue& LanguageProposer::DialogueOf(const std::string& id) {
  auto it = dialogues_.find(id);
  if (it != dialogues_.end()) return it->second;
  const int64_t now = MonotonicNowNs();
  while (!dialogue_order_.empty()) {
    auto front = dialogues_.find(dialogue_order_.front());
    const bool old = front == dialogues_.end() || now - front->second.began_ns > kDialogueHorizonNs;
    if (!old && dialogue_order_.size() < kMaxDialogues) break;
    if (front != dialogues_.end()) dialogues_.erase(front);
    dialogue_order_.pop_front();
  }
  dialogue_order_.push_back(id);
  Dialogue& d = dialogues_[id];
  d.began_ns = now;
  return d;
}

void LanguageProposer::OnInstruction(const groundcell::Instruction& in) {
  const std::string text = in.text().to_string();
  ParseOutput out;
  if (auto bad = Truncated(text, in.text_bytes())) {
    out = *bad;
  } else {
    out = spans::Timed("core", [&] { return ParseInstruction(text, lex_); });
  }
  Dialogue& d = DialogueOf(in.prov().dialogue().to_string());
  d = Dialogue{};
  d.began_ns = MonotonicNowNs();
  d.root = in.id();
  d.last = out.intent;
  d.text = text;
  Publish(in.id(), in.id(), in.prov(), in.said_at_s(), out, 0);
}

void LanguageProposer::OnAnswer(const groundcell::ClarificationAnswer& a, bool late) {
  const std::string dialogue = a.prov().dialogue().to_string();
  auto it = dialogues_.find(dialogue);
  Dialogue* open = it != dialogues_.end() && it->second.open != QUESTION_KIND_NONE ? &it->second : nullptr;
  if (open == nullptr) open = Resume(a);  // this run never saw the dialogue's question asked
  if (open == nullptr) {
    if (!late) {
      waiting_.emplace_back(a, MonotonicNowNs() + kAnswerWaitNs);  // its question may still be on the way
      return;
    }
    ParseOutput out;
    out.status = PARSE_STATUS_NO_OPEN_QUESTION;
    out.note = "no question is open in dialogue " + dialogue;
    Publish(a.id(), it == dialogues_.end() ? a.prov().root_id() : it->second.root, a.prov(), a.said_at_s(), out, 0);
    return;
  }
  Dialogue& d = *open;
  const std::string text = a.text().to_string();
  ParseOutput out;
  if (auto bad = Truncated(text, a.text_bytes())) {
    out = *bad;
  } else {
    out = AnswerTurn(text, d.open, d.ref, d.last, lex_, d.text);
  }
  d.open = QUESTION_KIND_NONE;
  d.last = out.intent;
  Publish(a.id(), d.root, a.prov(), a.said_at_s(), out, d.asked);
}

LanguageProposer::Dialogue* LanguageProposer::Resume(const groundcell::ClarificationAnswer& a) {
  const std::string dialogue = a.prov().dialogue().to_string();
  const uint64_t root = a.prov().root_id();
  // the question the answer names, else the latest asked in its dialogue about its instruction
  const Question* q = nullptr;
  if (auto named = questions_.find(a.parent_id()); named != questions_.end()) {
    if (named->second.dialogue == dialogue && named->second.root == root) q = &named->second;
  }
  if (q == nullptr) {
    for (const auto& [id, c] : questions_) {
      if (c.dialogue == dialogue && c.root == root && (q == nullptr || c.published_wall_ns > q->published_wall_ns)) q = &c;
    }
  }
  if (q == nullptr) return nullptr;
  auto known = dialogues_.find(dialogue);
  // a dialogue this run follows, whose question was answered already or which began anew: not resumed
  if (known != dialogues_.end() && (known->second.root != root || known->second.question_id == q->state.question_id())) {
    return nullptr;
  }
  Dialogue& d = DialogueOf(dialogue);
  d = Dialogue{};
  d.began_ns = MonotonicNowNs();
  d.root = root;
  d.last = q->state.reading();
  d.open = q->state.open_question();
  d.ref = q->state.ref().to_string();
  d.question_id = q->state.question_id();
  d.asked = q->state.questions_asked();
  ctx_.log().info("dialogue {} resumed from question {} on gc/verdict (asked before this run)", dialogue,
                  HexU64(d.question_id));
  return &d;
}

void LanguageProposer::OnVerdict(const groundcell::GateVerdict& v) {
  if (v.outcome() != OUTCOME_CLARIFY) return;
  if (questions_.emplace(v.id(), Question{v.prov().dialogue().to_string(), v.prov().root_id(),
                                          v.prov().published_wall_ns(), v.dialogue_state()})
          .second) {
    question_order_.push_back(v.id());
  }
  const int64_t now_wall = WallNowNs();
  while (!question_order_.empty()) {
    auto front = questions_.find(question_order_.front());
    const bool old = front == questions_.end() || now_wall - front->second.published_wall_ns > kDialogueHorizonNs;
    if (!old && question_order_.size() <= kMaxDialogues) break;
    if (front != questions_.end()) questions_.erase(front);
    question_order_.pop_front();
  }
  auto it = dialogues_.find(v.prov().dialogue().to_string());
  if (it == dialogues_.end() || it->second.root != v.prov().root_id()) return;
  if (it->second.question_id == v.id()) return;  // a transient-local repeat of a question already answered
  it->second.open = v.dialogue_state().open_question();
  it->second.ref = v.dialogue_state().ref();
  // the question's ref names an object of the reading it was asked about (the grounding gate asks
  // about the canonical intent, whose refs are not the parse's): the answer applies to that reading
  const groundcell::TypedIntent& reading = v.dialogue_state().reading();
  if (!reading.objects().empty() || !reading.goals().empty()) it->second.last = reading;
  it->second.question_id = v.id();
  it->second.asked = std::max(it->second.asked, v.dialogue_state().questions_asked());
}

void LanguageProposer::Tick() {
  const int64_t now = MonotonicNowNs();
  std::deque<std::pair<groundcell::ClarificationAnswer, int64_t>> still;
  auto waiting = std::move(waiting_);
  waiting_.clear();
  for (auto& [a, deadline] : waiting) {
    auto it = dialogues_.find(a.prov().dialogue().to_string());
    const bool open = it != dialogues_.end() && it->second.open != QUESTION_KIND_NONE;
    if (open || now >= deadline) {
      OnAnswer(a, true);
    } else {
      still.emplace_back(std::move(a), deadline);
    }
  }
  for (auto& w : still) waiting_.push_back(std::move(w));
}

void LanguageProposer::Publish(uint64_t parent, uint64_t root, const groundcell::Provenance& said_prov, double use_time,
                               const ParseOutput& out, uint32_t asked) {
  // the turn is the record said; its deadline is when it was said plus the end-to-end budget,
  // or sooner if the speaker's interface asked for less
  groundcell::Provenance turn = said_prov;
  turn.root_id(root);
  turn.turn_id(parent);
  const int64_t now = WallNowNs();
  turn.deadline_wall_ns(TurnDeadline(said_prov, budgets_, now));
  groundcell::ProposerCandidate c;
  c.parent_id(parent);
  c.prov(ChildProvenance(ctx_.name(), turn, versions_, use_time, budgets_.Of(STAGE_SCHEMA), now));
  c.proposer(Bounded(ctx_.name(), 32));
  c.status(out.status);
  c.intent(out.intent);
  c.flagged_forbidden(out.flagged_forbidden);
  c.flag_match(Bounded(out.flag_match, 128));
  for (size_t i = 0; i < out.unknown_words.size() && i < 16; ++i) {
    c.unknown_words().push_back(Bounded(out.unknown_words[i], 32));
  }
  c.note(Bounded(out.note, 256));
  c.questions_asked(asked);
  // derived from its content and parent, as the schema gate checks on a secure mesh
  c.id(LineageRecordId(STAGE_PROPOSER, parent, LineageHashesOf(c).stable));
  if (!out_.Write(c)) ctx_.log().error("candidate {} not published", HexU64(c.id()));
}

}  // namespace groundcell::proposer
