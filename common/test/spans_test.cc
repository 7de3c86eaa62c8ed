#include "groundcell/spans.hpp"

#include <gtest/gtest.h>
#include <stdlib.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <thread>

#include <nlohmann/json.hpp>

namespace groundcell {
namespace {

TEST(Spans, RecordedDurationsAreSummarisedByName) {
  spans::Enable();
  for (int i = 1; i <= 100; ++i) spans::Record("spans_test a", i * 1000);  // 1..100 us
  spans::Record("spans_test b", -5);                                       // two clocks: kept as 0
  {
    spans::Scope s("spans_test scope");
    std::this_thread::sleep_for(std::chrono::milliseconds(2));
  }
  const int answer = spans::Timed("spans_test timed", [] { return 42; });
  EXPECT_EQ(answer, 42);
  const nlohmann::json j = nlohmann::json::parse(spans::SummaryJson());
  const auto& a = j.at("spans_test a");
  EXPECT_EQ(a.at("count"), 100);
  EXPECT_NEAR(a.at("mean_us").get<double>(), 50.5, 1e-9);
  EXPECT_NEAR(a.at("p50_us").get<double>(), 51.0, 1e-9);
  EXPECT_NEAR(a.at("p99_us").get<double>(), 100.0, 1e-9);
  EXPECT_NEAR(a.at("max_us").get<double>(), 100.0, 1e-9);
  EXPECT_EQ(j.at("spans_test b").at("max_us"), 0.0);
  EXPECT_GE(j.at("spans_test scope").at("p50_us").get<double>(), 2000.0);
  EXPECT_EQ(j.at("spans_test timed").at("count"), 1);
}

TEST(Spans, DumpWritesTheSummaryWholeOrSaysWhyNot) {
  spans::Enable();
  spans::Record("spans_test dump", 1000);
  const std::filesystem::path dir =
      std::filesystem::temp_directory_path() / ("gc-spans-test-" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  ::setenv("GROUNDCELL_SPANS", dir.c_str(), 1);
  EXPECT_EQ(spans::Dump("svc"), "");
  std::ifstream in(dir / "svc.spans.json");
  std::stringstream text;
  text << in.rdbuf();
  EXPECT_EQ(nlohmann::json::parse(text.str()).at("spans_test dump").at("count"), 1);
  EXPECT_FALSE(std::filesystem::exists(dir / "svc.spans.json.tmp"));
  // a directory that is not there: an error naming the file, nothing written
  ::setenv("GROUNDCELL_SPANS", (dir / "missing").c_str(), 1);
  const std::string bad = spans::Dump("svc");
  EXPECT_NE(bad.find("missing/svc.spans.json"), std::string::npos) << bad;
  ::unsetenv("GROUNDCELL_SPANS");
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace groundcell
