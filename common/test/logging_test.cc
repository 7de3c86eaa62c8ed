#include "groundcell/logging.hpp"

#include <gtest/gtest.h>

#include <fstream>
#include <regex>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "support/scratch_dir.hpp"

namespace groundcell {
namespace {

class LoggingTest : public ::testing::Test {
 protected:
  std::vector<std::string> Lines(const std::string& file) {
    std::ifstream in(file);
    std::vector<std::string> out;
    for (std::string line; std::getline(in, line);) out.push_back(line);
    return out;
  }

  testing::ScratchDir scratch_{"gc_log_test_"};
  const std::string dir_ = scratch_.path();
};

TEST_F(LoggingTest, JsonLinesWithEscapedMessage) {
  const std::string file = dir_ + "/logs/nested/svc.log";  // the directory is created
  const std::string tricky = "say \"hi\"\nback\\slash\tand {braces}";
  {
    auto log = MakeJsonLogger("svc", file);
    log->info("{}", tricky);
    log->info("plain message {}", 42);
    log->debug("below the level: not written");
    log->flush();
  }
  const std::vector<std::string> lines = Lines(file);
  ASSERT_EQ(lines.size(), 2u);
  std::vector<std::string> msgs;
  for (const std::string& line : lines) {
    nlohmann::json j;
    ASSERT_NO_THROW(j = nlohmann::json::parse(line)) << line;
    ASSERT_TRUE(j.is_object());
    EXPECT_EQ(j.size(), 4u) << line;
    ASSERT_TRUE(j.contains("ts"));
    ASSERT_TRUE(j.contains("level"));
    ASSERT_TRUE(j.contains("service"));
    ASSERT_TRUE(j.contains("msg"));
    EXPECT_EQ(j["level"], "info");
    EXPECT_EQ(j["service"], "svc");
    EXPECT_TRUE(std::regex_match(j["ts"].get<std::string>(),
                                 std::regex(R"(\d{4}-\d{2}-\d{2}T\d{2}:\d{2}:\d{2}\.\d{3}Z)")))
        << j["ts"];
    msgs.push_back(j["msg"].get<std::string>());
  }
  EXPECT_EQ(msgs[0], tricky);
  EXPECT_EQ(msgs[1], "plain message 42");
  // the keys come in a fixed order
  EXPECT_EQ(lines[1].rfind("{\"ts\":", 0), 0u) << lines[1];
}

TEST_F(LoggingTest, AppendsAndLevels) {
  const std::string file = dir_ + "/svc.log";
  {
    auto log = MakeJsonLogger("svc", file);
    log->warn("careful");
    log->error("broken");
  }
  {
    auto log = MakeJsonLogger("svc", file);
    log->info("again");
  }
  const std::vector<std::string> lines = Lines(file);
  ASSERT_EQ(lines.size(), 3u);
  EXPECT_EQ(nlohmann::json::parse(lines[0])["level"], "warning");
  EXPECT_EQ(nlohmann::json::parse(lines[1])["level"], "error");
  EXPECT_EQ(nlohmann::json::parse(lines[2])["msg"], "again");
}

TEST_F(LoggingTest, InvalidUtf8IsReplaced) {
  const std::string file = dir_ + "/utf.log";
  {
    auto log = MakeJsonLogger("svc", file);
    log->info("bad \xff byte");
  }
  const std::vector<std::string> lines = Lines(file);
  ASSERT_EQ(lines.size(), 1u);
  const nlohmann::json j = nlohmann::json::parse(lines[0]);
  const std::string msg = j["msg"].get<std::string>();
  EXPECT_EQ(msg.rfind("bad ", 0), 0u);
  EXPECT_NE(msg.find("byte"), std::string::npos);
}

}  // namespace
}  // namespace groundcell
