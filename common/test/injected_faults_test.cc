#include "groundcell/injected_faults.hpp"

#include <gtest/gtest.h>

#include <fstream>

#include "groundcell/error.hpp"
#include "support/scratch_dir.hpp"

namespace groundcell {
namespace {

TEST(InjectedFaultsTest, WrittenFaultsReadBackAndNoFileIsNoFault) {
  testing::ScratchDir dir("gc-faults-");
  const std::string file = InjectedFaultsFile(dir.path(), "grounding_gate");
  EXPECT_EQ(file, dir.path() + "/state/grounding_gate.faults");
  EXPECT_EQ(ReadInjectedFaults(file), InjectedFaults{}) << "no file: no fault";
  WriteInjectedFaults(file, InjectedFaults{750});
  EXPECT_EQ(ReadInjectedFaults(file).input_delay_ms, 750);
  WriteInjectedFaults(file, InjectedFaults{0});
  EXPECT_EQ(ReadInjectedFaults(file).input_delay_ms, 0);
  EXPECT_THROW(WriteInjectedFaults(file, InjectedFaults{-1}), Error);
  EXPECT_THROW(WriteInjectedFaults(file, InjectedFaults{60001}), Error);
}

TEST(InjectedFaultsTest, ABadFileIsAnErrorNamingTheFileAndTheFault) {
  testing::ScratchDir dir("gc-faults-");
  const std::string file = dir.path() + "/x.faults";
  auto message_for = [&](const std::string& content) {
    std::ofstream(file) << content;
    try {
      ReadInjectedFaults(file);
    } catch (const Error& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  EXPECT_NE(message_for("{not json").find("not JSON"), std::string::npos);
  EXPECT_NE(message_for("[1]").find("expected an object"), std::string::npos);
  EXPECT_NE(message_for(R"({"drop": 0.1})").find("unknown fault 'drop'"), std::string::npos);
  EXPECT_NE(message_for(R"({"input_delay_ms": "500"})").find("input_delay_ms"), std::string::npos);
  EXPECT_NE(message_for(R"({"input_delay_ms": 90000})").find("0 to 60000"), std::string::npos);
  EXPECT_NE(message_for(R"({"input_delay_ms": 2.5})").find(file), std::string::npos);
}

}  // namespace
}  // namespace groundcell
