#include "groundcell/lineage_keys.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "groundcell/error.hpp"
#include "support/scratch_dir.hpp"

namespace groundcell {
namespace {

class LineageKeysTest : public ::testing::Test {
 protected:
  void SetUp() override {
    std::filesystem::create_directories(dir_ + "/identities");
    MakeLineageKeys(dir_, "grounding_gate");
    MakeLineageKeys(dir_, "geometry_gate");
  }
  testing::ScratchDir scratch_{"gc-lineage-keys-"};
  const std::string dir_ = scratch_.path();
};

TEST_F(LineageKeysTest, ASignatureVerifiesAsItsSignersAndNobodyElses) {
  const LineageSigner grounding(dir_, "grounding_gate");
  const LineageVerifier cell(dir_);
  EXPECT_EQ(cell.size(), 2u);
  const std::string hash = "3f1c0a-content-hash";
  const LineageSignature sig = grounding.Sign(hash);
  EXPECT_TRUE(cell.Verify("grounding_gate", hash, sig));
  EXPECT_FALSE(cell.Verify("geometry_gate", hash, sig)) << "another gate's key does not vouch for it";
  EXPECT_FALSE(cell.Verify("grounding_gate", hash + "x", sig)) << "a changed record";
  LineageSignature flipped = sig;
  flipped[10] ^= 1;
  EXPECT_FALSE(cell.Verify("grounding_gate", hash, flipped));
  EXPECT_FALSE(cell.Verify("rogue", hash, sig)) << "an identity the cell does not know";
}

TEST_F(LineageKeysTest, AMissingOrForeignKeyIsAnErrorNamingItsFile) {
  EXPECT_THROW(LineageSigner(dir_, "perception"), Error);
  std::ofstream(dir_ + "/identities/bad.lineage.pub") << "-----BEGIN PUBLIC KEY-----\nnot a key\n-----END PUBLIC KEY-----\n";
  try {
    LineageVerifier v(dir_);
    FAIL() << "a corrupt public key was taken";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("bad.lineage.pub"), std::string::npos) << e.what();
  }
  EXPECT_EQ(std::filesystem::status(LineageKeyFile(dir_, "grounding_gate")).permissions() & std::filesystem::perms::all,
            std::filesystem::perms::owner_read | std::filesystem::perms::owner_write);
}

}  // namespace
}  // namespace groundcell
