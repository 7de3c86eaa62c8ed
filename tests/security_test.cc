// DDS Security across the two vendors (issue "Authority enforced by the transport", items 1 and 5;
// docs/security.md): the independent evaluator on Cyclone DDS and a Fast DDS participant, each
// with its identity from `groundcell pki init`, shake hands and exchange encrypted records; a
// participant without credentials sees none of them.
#include <gtest/gtest.h>

#include <atomic>
#include <chrono>
#include <filesystem>
#include <fstream>
#include <thread>

#include "gc_records_fast.hpp"
#include "groundcell/error.hpp"
#include "groundcell/fastdds_bus.hpp"
#include "groundcell/qos.hpp"
#include "groundcell/topics.hpp"
#include "pki_core.hpp"
#include "support/process.hpp"

namespace groundcell {
namespace {

using namespace std::chrono_literals;
constexpr int kDomain = 80;

class SecurityTest : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = (std::filesystem::temp_directory_path() / ("gc-security-" + std::to_string(::getpid()))).string();
    std::filesystem::remove_all(dir_);
    std::filesystem::create_directories(dir_ + "/run");
    pki::PkiOptions o;
    o.dir = dir_ + "/pki";
    o.cell_id = "default@1";
    pki::Init(o, pki::MeshIdentities({"schema_gate", "evaluator"}, {"shift_lead"}));
    std::ofstream(dir_ + "/cyclone-security.xml") << CycloneSecurityXml({o.dir, "evaluator"});
  }
  void TearDown() override { std::filesystem::remove_all(dir_); }

  /** Counts the evaluator's heartbeats `bus` receives within `t`. */
  static int EvaluatorHeartbeats(FastDdsBus& bus, std::chrono::seconds t, int enough) {
    std::atomic<int> n{0};
    auto sub = bus.Subscribe(topics::kHeartbeat, [&](const groundcell::Heartbeat& hb, const SampleInfo&) {
      if (hb.service() == "evaluator") ++n;
    }, {}, "*");
    const auto end = std::chrono::steady_clock::now() + t;
    while (n < enough && std::chrono::steady_clock::now() < end) std::this_thread::sleep_for(50ms);
    return n;
  }

  std::string dir_;
};

TEST_F(SecurityTest, TheCycloneEvaluatorAndASecureFastDdsParticipantExchangeRecordsAndNoOneElseSeesThem) {
  testing::Background evaluator(
      {testing::Bin("gc-evaluator"), "--name", "evaluator", "--domain", std::to_string(kDomain), "--run-dir",
       dir_ + "/run", "--log-dir", dir_ + "/run"},
      {{"CYCLONEDDS_URI", "file://" + SourceRoot() + "/qos/cyclonedds.xml,file://" + dir_ + "/cyclone-security.xml"}});
  FastDdsBusOptions secure{kDomain, DefaultQosFile(), "groundcell.participant", "cli"};
  secure.security = {dir_ + "/pki", "cli"};
  FastDdsBus cli(secure);
  // authenticated, permitted to read gc/*, the evaluator's heartbeats arrive (Cyclone starts the
  // handshake with ECDH: its identity's GUID sorts lowest)
  EXPECT_GE(EvaluatorHeartbeats(cli, 30s, 5), 5) << testing::LogTails(dir_ + "/run");
  // a participant without credentials sees nothing of the secure domain
  FastDdsBus rogue({kDomain, DefaultQosFile(), "groundcell.participant", "rogue"});
  EXPECT_EQ(EvaluatorHeartbeats(rogue, 5s, 1), 0);
}

// Access control on the writing side: an identity with a valid certificate cannot even create a
// writer for a topic its permissions do not grant (Fast DDS refuses it locally, and a remote
// reader's access control would refuse its match).
TEST_F(SecurityTest, AnIdentityCanWriteOnlyWhatItsPermissionsGrant) {
  auto bus_as = [&](const std::string& who) {
    FastDdsBusOptions o{kDomain, DefaultQosFile(), "groundcell.participant", who};
    o.security = {dir_ + "/pki", who};
    return std::make_unique<FastDdsBus>(o);
  };
  {
    auto cli = bus_as("cli");
    EXPECT_NO_THROW(cli->Advertise(topics::kInstruction));
    EXPECT_THROW(cli->Advertise(topics::kSent), Error);
    EXPECT_THROW(cli->Advertise(topics::kVerdict), Error);
    EXPECT_THROW(cli->Advertise(topics::kApprovalDecision), Error);
    EXPECT_THROW(cli->Advertise(topics::kIntent), Error);
  }
  {
    auto console = bus_as("console-shift_lead");
    EXPECT_NO_THROW(console->Advertise(topics::kApprovalDecision));
    EXPECT_THROW(console->Advertise(topics::kSent), Error);
  }
  {
    auto gate = bus_as("schema_gate");
    EXPECT_NO_THROW(gate->Advertise(topics::kIntent));
    EXPECT_NO_THROW(gate->Advertise(topics::kVerdict));
    EXPECT_THROW(gate->Advertise(topics::kProjected), Error);
  }
}

}  // namespace
}  // namespace groundcell
