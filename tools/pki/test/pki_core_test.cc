// The cell's PKI: what `groundcell pki init` makes verifies as both DDS vendors verify it, keys are
// the owner's alone, the evaluator starts every handshake, and regenerating or revoking one
// identity is one call that leaves the others valid.
#include "pki_core.hpp"

#include <gtest/gtest.h>
#include <sys/stat.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>

#include "groundcell/error.hpp"

namespace groundcell::pki {
namespace {

class PkiTest : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = std::filesystem::temp_directory_path() / ("gc-pki-" + std::to_string(::getpid()));
    std::filesystem::remove_all(dir_);
    o_.dir = dir_.string();
    o_.cell_id = "default@1";
  }
  void TearDown() override { if (!getenv("GC_KEEP")) std::filesystem::remove_all(dir_); }
  std::vector<IdentitySpec> Specs() const {
    return MeshIdentities({"schema_gate", "approval_gate", "geometry_gate", "evaluator", "watchdog"}, {"shift_lead"});
  }
  static mode_t Mode(const std::string& f) {
    struct stat st {};
    ::stat(f.c_str(), &st);
    return st.st_mode & 0777;
  }
  std::filesystem::path dir_;
  PkiOptions o_;
};

TEST_F(PkiTest, PermissionsFollowThePublishersOfTheTopicTable) {
  const auto specs = Specs();
  auto of = [&](const std::string& n) {
    for (const auto& s : specs) {
      if (s.name == n) return s.publishes;
    }
    return std::vector<std::string>{};
  };
  auto has = [](const std::vector<std::string>& v, const std::string& t) {
    return std::find(v.begin(), v.end(), t) != v.end();
  };
  EXPECT_TRUE(has(of("schema_gate"), "gc/intent"));
  EXPECT_FALSE(has(of("geometry_gate"), "gc/intent"));
  EXPECT_TRUE(has(of("approval_gate"), "gc/sent"));
  EXPECT_FALSE(has(of("schema_gate"), "gc/sent"));
  EXPECT_TRUE(has(of("console-shift_lead"), "gc/approval_decision"));
  EXPECT_FALSE(has(of("console-shift_lead"), "gc/verdict"));
  EXPECT_TRUE(has(of("cli"), "gc/instruction"));
  EXPECT_FALSE(has(of("cli"), "gc/verdict"));
  EXPECT_FALSE(has(of("cli"), "gc/approval_decision")) << "the CLI writes instructions, answers, playback only";
  EXPECT_EQ(of("cli"), (std::vector<std::string>{"gc/instruction", "gc/answer", "gc/playback"}));
  EXPECT_TRUE(has(of("watchdog"), "gc/heartbeat"));
  EXPECT_FALSE(has(of("cli"), "gc/heartbeat"));
}

// Each identity beats only in the partition of its own name; perception reads only playback
// requests; the gates read what their nodes subscribe to; the observers and the supervisor read
// every service's heartbeats.
TEST_F(PkiTest, HeartbeatsAreGrantedInTheIdentitysOwnPartitionAndReadersOnlyWhatTheyRead) {
  const auto ids = Init(o_, MeshIdentities({"perception", "geometry_gate", "watchdog"}, {}));
  auto perms = [&](const std::string& n) {
    for (const Identity& id : ids) {
      if (id.name == n) return VerifySigned(id.permissions_p7s, o_.dir + "/ca.pem");
    }
    ADD_FAILURE() << "no identity " << n;
    return std::string();
  };
  const std::string geometry = perms("geometry_gate");
  EXPECT_NE(geometry.find("<publish><topics><topic>gc/heartbeat</topic></topics><partitions><partition>geometry_gate"
                          "</partition></partitions></publish>"),
            std::string::npos)
      << geometry;
  EXPECT_EQ(geometry.find("<partition>watchdog</partition>"), std::string::npos);
  EXPECT_NE(geometry.find("<subscribe><topics><topic>gc/proposal</topic><topic>gc/scene</topic></topics></subscribe>"),
            std::string::npos)
      << geometry;
  EXPECT_EQ(geometry.find("gc/*"), std::string::npos) << "a gate reads only its inputs";
  EXPECT_EQ(ReadsOf("perception"), std::vector<std::string>{"gc/playback"});
  const std::string watchdog = perms("watchdog");
  EXPECT_NE(watchdog.find("<subscribe><topics><topic>gc/heartbeat</topic></topics><partitions><partition>*"), std::string::npos)
      << watchdog;
  const std::string cli = perms("cli");
  EXPECT_EQ(cli.find("<publish><topics><topic>gc/heartbeat"), std::string::npos) << "the CLI never beats";
  EXPECT_NE(perms("supervisor").find("<subscribe><topics><topic>gc/heartbeat</topic></topics></subscribe>"),
            std::string::npos);
}

TEST_F(PkiTest, InitMakesSignedDocumentsAndIdentitiesTheCaVouchesFor) {
  const auto ids = Init(o_, Specs());
  ASSERT_EQ(ids.size(), 9u);  // five services, the web console and one approver's, the supervisor, the CLI
  EXPECT_EQ(Mode(o_.dir + "/ca.key"), 0600u);
  EXPECT_NE(VerifySigned(o_.dir + "/governance.p7s", o_.dir + "/ca.pem").find("<domain_access_rules>"),
            std::string::npos);
  for (const Identity& id : ids) {
    EXPECT_EQ(Mode(id.key), 0600u) << id.key;
    EXPECT_EQ(Mode(o_.dir + "/identities/" + id.name + ".lineage.key"), 0600u) << id.name << "'s lineage key";
    EXPECT_EQ(CheckIdentity(id.certificate, o_.dir), "") << id.name;
    const std::string perms = VerifySigned(id.permissions_p7s, o_.dir + "/ca.pem");
    EXPECT_NE(perms.find("<subject_name>" + id.subject + "</subject_name>"), std::string::npos) << perms;
    EXPECT_EQ(id.subject.find("CN="), 0u) << "RFC 2253 order: " << id.subject;
  }
  // a document changed after signing does not verify
  std::string signed_text;
  {
    std::ifstream in(o_.dir + "/governance.p7s");
    std::stringstream ss;
    ss << in.rdbuf();
    signed_text = ss.str();
  }
  const auto at = signed_text.find("ENCRYPT");
  ASSERT_NE(at, std::string::npos);
  signed_text.replace(at, 7, "NONE\n  ");
  std::ofstream(o_.dir + "/forged.p7s") << signed_text;
  EXPECT_THROW(VerifySigned(o_.dir + "/forged.p7s", o_.dir + "/ca.pem"), Error);
  EXPECT_THROW(Init(o_, Specs()), Error) << "a second init never overwrites the CA";
}

TEST_F(PkiTest, TheEvaluatorsGuidSortsBelowEveryOtherSoCycloneStartsEachHandshake) {
  const auto ids = Init(o_, Specs());
  std::string evaluator;
  for (const Identity& id : ids) {
    if (id.name == "evaluator") evaluator = GuidPrefixHex(id.certificate);
  }
  ASSERT_FALSE(evaluator.empty());
  for (const Identity& id : ids) {
    if (id.name != "evaluator") EXPECT_LT(evaluator, GuidPrefixHex(id.certificate)) << id.name;
  }
}

TEST_F(PkiTest, RegenerateAndRevokeTouchOneIdentity) {
  const auto ids = Init(o_, Specs());
  std::string old_cert;
  for (const Identity& id : ids) {
    if (id.name == "approval_gate") old_cert = id.certificate + ".old";
  }
  std::filesystem::copy_file(o_.dir + "/identities/approval_gate.pem", old_cert);
  IdentitySpec spec;
  for (const auto& s : Specs()) {
    if (s.name == "approval_gate") spec = s;
  }
  const Identity again = Regenerate(o_, spec);
  EXPECT_EQ(CheckIdentity(again.certificate, o_.dir), "");
  EXPECT_NE(CheckIdentity(old_cert, o_.dir), "") << "the replaced certificate is revoked";
  EXPECT_EQ(CheckIdentity(o_.dir + "/identities/schema_gate.pem", o_.dir), "") << "the others stay valid";

  std::filesystem::copy_file(o_.dir + "/identities/schema_gate.pem", o_.dir + "/schema_gate.pem.kept");
  Revoke(o_, "schema_gate");
  EXPECT_FALSE(std::filesystem::exists(o_.dir + "/identities/schema_gate.key"));
  EXPECT_NE(CheckIdentity(o_.dir + "/schema_gate.pem.kept", o_.dir).find("revoked"), std::string::npos);
  EXPECT_EQ(List(o_.dir).size(), 8u);
  EXPECT_THROW(Revoke(o_, "schema_gate"), Error);
}

}  // namespace
}  // namespace groundcell::pki
