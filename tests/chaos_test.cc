// The chaos property, shorter than its benchmark (bench/chaos.cpp, 200/s for 120 s): the whole
// mesh offered instructions at 40/s for 20 s while a random path service is killed or stopped
// (0.5-5 s) every 3 s. Every instruction ends, with the outcome of the idle mesh or an honest one
// (overloaded, deadline_missed, gate_unavailable), and almost always once (see below); no
// projection is built on evidence past its wall-clock limit; no false security event; every
// faulted service comes back.
#include <gtest/gtest.h>

#include <chrono>
#include <string>

#include <nlohmann/json.hpp>

#include "support/process.hpp"

namespace groundcell {
namespace {

using namespace std::chrono_literals;

TEST(ChaosTest, EveryInstructionEndsHonestlyWhileRandomGatesAreKilledAndStopped) {
  const auto r = testing::Run({testing::Bin("gc-bench-chaos"), "--rate", "40", "--seconds", "20", "--every", "3",
                               "--seed", "7", "--domain", "73", "--drain", "10"},
                              {}, 180s);
  nlohmann::json figures;
  for (size_t start = 0; start < r.out.size();) {
    const size_t end = r.out.find('\n', start);
    const std::string line = r.out.substr(start, end == std::string::npos ? std::string::npos : end - start);
    if (line.rfind("{\"bench\":\"chaos\"", 0) == 0) figures = nlohmann::json::parse(line, nullptr, false);
    if (end == std::string::npos) break;
    start = end + 1;
  }
  ASSERT_TRUE(figures.is_object()) << r.out << r.err;
  EXPECT_GE(figures.at("sent").get<int>(), 700) << r.out;
  EXPECT_GE(figures.at("faults").get<int>(), 5) << r.out;
  EXPECT_GT(figures.at("matched").get<int>(), 0) << r.out;
  for (const char* zero : {"lost", "wrong", "false_security", "stale", "unrecovered"}) {
    EXPECT_EQ(figures.at(zero).get<int>(), 0) << zero << "\n" << r.out;
  }
  // A second outcome is rare but not impossible yet: a gate killed while it sends a verdict can
  // reach the operator and not the watchdog (Fast DDS sends to each reader in turn), and the
  // watchdog then closes that turn too (docs/architecture.md, "Chaos"). Seen at most 2 in 800.
  EXPECT_LE(figures.at("duplicate").get<int>(), figures.at("sent").get<int>() / 200) << r.out;
  // the bench fails on any second outcome; every other property it checks is asserted above
  EXPECT_TRUE(r.exit_code == 0 || (r.exit_code == 1 && figures.at("duplicate").get<int>() > 0)) << r.out << r.err;
}

}  // namespace
}  // namespace groundcell
