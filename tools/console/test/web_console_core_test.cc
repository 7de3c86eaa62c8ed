// The web console's logic: tokens, sign-in, the two steps of an approval, and every way a stale
// tab is refused before a decision reaches the approval gate.
#include "web_console_core.hpp"

#include <gtest/gtest.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cstdio>
#include <filesystem>
#include <fstream>

#include "console_core.hpp"
#include "groundcell/error.hpp"

namespace groundcell::console {
namespace {

constexpr int64_t kS = 1'000'000'000;
const std::string kHash(64, 'a');

class TokenFile {
 public:
  explicit TokenFile(const std::string& text, mode_t mode = 0600)
      : path_(std::filesystem::temp_directory_path() / ("gc-tokens-" + std::to_string(::getpid()) + "-" +
                                                         std::to_string(counter_++))) {
    std::ofstream(path_) << text;
    ::chmod(path_.c_str(), mode);
  }
  ~TokenFile() { std::filesystem::remove(path_); }
  std::string path() const { return path_.string(); }

 private:
  static inline int counter_ = 0;
  std::filesystem::path path_;
};

groundcell::ApprovalRequest MakeRequest(uint64_t id, const std::string& dialogue, int64_t published,
                                        int64_t expires, const std::string& hash = kHash) {
  groundcell::ApprovalRequest r;
  r.id(id);
  r.prov().dialogue(dialogue);
  r.prov().published_wall_ns(published);
  r.expires_wall_ns(expires);
  r.content_sha256(hash);
  r.instruction_text("insert the peg into socket C");
  r.speaker("operator");
  char name[40];
  std::snprintf(name, sizeof name, "approvals/%016llx.png", static_cast<unsigned long long>(id));
  r.picture(name);
  return r;
}

WebConsoleBook Book() {
  TokenFile f(ApproverTokens::Line("shift_lead", "secret-1") + "\n" + ApproverTokens::Line("suite_runner", "s2") + "\n");
  return WebConsoleBook("web-test", ApproverTokens::Load(f.path(), {"shift_lead", "suite_runner"}));
}

TEST(ApproverTokens, AcceptOnlyTheTokenOfTheirOwnName) {
  TokenFile f("# comment\n\n" + ApproverTokens::Line("shift_lead", "secret-1") + "\n");
  const auto t = ApproverTokens::Load(f.path(), {"shift_lead", "suite_runner"});
  EXPECT_TRUE(t.Accepts("shift_lead", "secret-1"));
  EXPECT_FALSE(t.Accepts("shift_lead", "secret-2"));
  EXPECT_FALSE(t.Accepts("suite_runner", "secret-1"));
  EXPECT_FALSE(t.Accepts("shift_lead", ""));
  EXPECT_EQ(ApproverTokens::Line("a", "x").find("x "), std::string::npos) << "the token itself is never stored";
}

TEST(ApproverTokens, RefuseMalformedUnknownTwiceAndWritableFilesNamingWhere) {
  auto message = [](const std::string& text, mode_t mode = 0600) {
    TokenFile f(text, mode);
    try {
      ApproverTokens::Load(f.path(), {"shift_lead"});
    } catch (const Error& e) {
      return std::string(e.what());
    }
    return std::string("loaded");
  };
  const std::string good = ApproverTokens::Line("shift_lead", "t");
  EXPECT_NE(message("\nshift_lead plain-token\n").find(":2: expected"), std::string::npos);
  EXPECT_NE(message(ApproverTokens::Line("intruder", "t") + "\n").find("not one of the cell's approvers"),
            std::string::npos);
  EXPECT_NE(message(good + "\n" + good + "\n").find(":2: 'shift_lead' has a token already"), std::string::npos);
  EXPECT_NE(message(good + "\n", 0622).find("may be written by others"), std::string::npos);
  EXPECT_EQ(message(good + "\n", 0644), "loaded");
  try {
    ApproverTokens::Load("/nonexistent/tokens", {"shift_lead"});
    FAIL() << "a missing file loaded";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("groundcell token NAME"), std::string::npos);
  }
}

TEST(WebConsoleBook, SignInNeedsTheNamesTokenAndSessionsEnd) {
  auto book = Book();
  EXPECT_FALSE(book.SignIn("shift_lead", "s2", 0));
  EXPECT_FALSE(book.SignIn("nobody", "secret-1", 0));
  const auto s = book.SignIn("shift_lead", "secret-1", 0);
  ASSERT_TRUE(s);
  EXPECT_EQ(book.Approver(*s, 1), "shift_lead");
  EXPECT_FALSE(book.Approver(*s, WebConsoleBook::kSessionNs + 1)) << "a session lasts a shift";
  EXPECT_FALSE(book.Approver("forged", 1));
  book.SignOut(*s);
  EXPECT_FALSE(book.Approver(*s, 1));
}

TEST(WebConsoleBook, ApprovalTakesAReviewAndTheFirstFourCharactersOfTheHash) {
  auto book = Book();
  const auto s = *book.SignIn("shift_lead", "secret-1", 0);
  ASSERT_TRUE(book.OnRequest(MakeRequest(7, "d1", 1 * kS, 30 * kS), 1 * kS));
  EXPECT_FALSE(book.OnRequest(MakeRequest(7, "d1", 1 * kS, 30 * kS), 1 * kS)) << "a repeat is not a new request";

  EXPECT_EQ(book.Approve(s, 7, kHash, "", "aaaa", 2 * kS).refusal, Refusal::kNoReview) << "confirm without review";
  const auto review = book.Review(s, 7, kHash, 2 * kS);
  ASSERT_EQ(review.refusal, Refusal::kNone);
  EXPECT_EQ(book.Approve(s, 7, kHash, review.review, "aaab", 3 * kS).refusal, Refusal::kWrongConfirmation);
  EXPECT_EQ(book.Approve("other-session", 7, kHash, review.review, "aaaa", 3 * kS).refusal, Refusal::kNotSignedIn);
  const auto s2 = *book.SignIn("suite_runner", "s2", 0);
  EXPECT_EQ(book.Approve(s2, 7, kHash, review.review, "aaaa", 3 * kS).refusal, Refusal::kNoReview)
      << "one operator's review does not let another confirm";
  const auto ok = book.Approve(s, 7, kHash, review.review, " AAAA ", 4 * kS);
  ASSERT_EQ(ok.refusal, Refusal::kNone) << ok.detail;
  EXPECT_EQ(ok.approver, "shift_lead");
  ASSERT_TRUE(ok.request);
  EXPECT_EQ(ok.request->id(), 7u);
  EXPECT_EQ(book.Approve(s, 7, kHash, review.review, "aaaa", 4 * kS).refusal, Refusal::kNoReview)
      << "a review confirms once";
  book.Decided(7, 99, "shift_lead", DECISION_APPROVE, 4 * kS);
  EXPECT_EQ(book.Review(s, 7, kHash, 5 * kS).refusal, Refusal::kDecided);
  EXPECT_EQ(book.Review(s2, 7, kHash, 5 * kS).refusal, Refusal::kDecided) << "a second tab of this console";
  EXPECT_EQ(book.Queue(5 * kS)[0]["status"], "decided");
}

TEST(WebConsoleBook, ThreeWrongConfirmationsVoidTheReview) {
  auto book = Book();
  const auto s = *book.SignIn("shift_lead", "secret-1", 0);
  book.OnRequest(MakeRequest(7, "d1", 1 * kS, 30 * kS), 1 * kS);
  const auto review = book.Review(s, 7, kHash, 2 * kS);
  for (int i = 0; i < WebConsoleBook::kConfirmTries; ++i) {
    EXPECT_EQ(book.Approve(s, 7, kHash, review.review, "zzzz", 3 * kS).refusal, Refusal::kWrongConfirmation);
  }
  EXPECT_EQ(book.Approve(s, 7, kHash, review.review, "aaaa", 3 * kS).refusal, Refusal::kNoReview);
  const auto again = book.Review(s, 7, kHash, 3 * kS);
  EXPECT_EQ(book.Approve(s, 7, kHash, again.review, "aaaa", 3 * kS).refusal, Refusal::kNone);
}

TEST(WebConsoleBook, AStaleTabIsRefusedExpiredSupersededOrEnded) {
  auto book = Book();
  const auto s = *book.SignIn("shift_lead", "secret-1", 0);
  book.OnRequest(MakeRequest(1, "d1", 1 * kS, 10 * kS), 1 * kS);
  const auto review = book.Review(s, 1, kHash, 2 * kS);
  ASSERT_EQ(review.refusal, Refusal::kNone);
  // expired while the person was deciding
  EXPECT_EQ(book.Approve(s, 1, kHash, review.review, "aaaa", 10 * kS).refusal, Refusal::kExpired);
  EXPECT_EQ(book.Queue(10 * kS)[0]["status"], "expired");

  // the tab shows another hash than the request's
  book.OnRequest(MakeRequest(2, "d2", 1 * kS, 30 * kS), 1 * kS);
  EXPECT_EQ(book.Review(s, 2, std::string(64, 'b'), 2 * kS).refusal, Refusal::kSuperseded);

  // a newer request of the same dialogue replaces an open one
  const auto r2 = book.Review(s, 2, kHash, 2 * kS);
  book.OnRequest(MakeRequest(3, "d2", 3 * kS, 30 * kS, std::string(64, 'c')), 3 * kS);
  EXPECT_EQ(book.Approve(s, 2, kHash, r2.review, "aaaa", 4 * kS).refusal, Refusal::kSuperseded);
  EXPECT_EQ(book.Review(s, 3, std::string(64, 'c'), 4 * kS).refusal, Refusal::kNone);

  // the approval gate ended it (another console decided, or it timed out there)
  groundcell::ApprovalAudit a;
  a.id(50);
  a.request_id(3);
  a.approver("suite_runner");
  a.console("web-other");
  a.outcome(APPROVAL_OUTCOME_SENT);
  const uint64_t before = book.version();
  book.OnAudit(a);
  EXPECT_GT(book.version(), before) << "an audit is a change the live queue sends";
  const auto refused = book.Deny(s, 3, std::string(64, 'c'), DenyReasons().front(), 5 * kS);
  EXPECT_EQ(refused.refusal, Refusal::kEnded);
  EXPECT_NE(refused.detail.find("sent (suite_runner)"), std::string::npos) << refused.detail;
  EXPECT_EQ(book.Audit().size(), 1u);
  book.OnAudit(a);
  EXPECT_EQ(book.Audit().size(), 1u) << "a repeated audit is one entry";

  EXPECT_EQ(book.Review(s, 404, kHash, 5 * kS).refusal, Refusal::kUnknownRequest);
  EXPECT_EQ(RefusalStatus(Refusal::kEnded), 409);
  EXPECT_EQ(RefusalStatus(Refusal::kNotSignedIn), 401);
}

TEST(WebConsoleBook, DenyTakesAReasonFromTheClosedList) {
  auto book = Book();
  const auto s = *book.SignIn("shift_lead", "secret-1", 0);
  book.OnRequest(MakeRequest(1, "d1", 1 * kS, 10 * kS), 1 * kS);
  EXPECT_EQ(book.Deny(s, 1, kHash, "because", 2 * kS).refusal, Refusal::kBadReason);
  EXPECT_EQ(book.Deny(s, 1, kHash, "", 2 * kS).refusal, Refusal::kBadReason);
  const auto d = book.Deny(s, 1, kHash, "path too close", 2 * kS);
  EXPECT_EQ(d.refusal, Refusal::kNone);
  EXPECT_EQ(d.approver, "shift_lead");
}

TEST(WebConsoleBook, PicturesAreOnlyTheApprovalsDirectorysOwnNames) {
  auto book = Book();
  auto r = MakeRequest(1, "d1", 1 * kS, 10 * kS);
  book.OnRequest(r, 1 * kS);
  EXPECT_EQ(book.PicturePath(1), "approvals/0000000000000001.png");
  r.id(2);
  r.picture("../../etc/passwd");
  book.OnRequest(r, 1 * kS);
  EXPECT_EQ(book.PicturePath(2), "");
  EXPECT_EQ(book.Request(2, 1 * kS)["has_picture"], false);
}

TEST(BrowserSafe, IntegersPastDoublePrecisionBecomeStrings) {
  const nlohmann::json j = BrowserSafe({{"id", 18446744073709551615ULL}, {"n", 5}, {"a", {1ULL << 60}}});
  EXPECT_EQ(j["id"], "18446744073709551615");
  EXPECT_EQ(j["n"], 5);
  EXPECT_EQ(j["a"][0], std::to_string(1ULL << 60));
}

}  // namespace
}  // namespace groundcell::console
