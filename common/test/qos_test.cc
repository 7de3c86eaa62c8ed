#include "groundcell/qos.hpp"

#include <gtest/gtest.h>

#include <fastdds/dds/domain/DomainParticipantFactory.hpp>
#include <fastrtps/xmlparser/XMLProfileManager.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <functional>
#include <sstream>
#include <string>

#include "groundcell/error.hpp"
#include "groundcell/topics.hpp"
#include "support/expect_error.hpp"
#include "support/scratch_dir.hpp"

namespace groundcell {
namespace {

using namespace std::chrono_literals;

const std::string kSource = GC_SOURCE_DIR;
const std::string kQosFile = kSource + "/qos/fastdds/groundcell.xml";

TEST(QosLibrary, HeartbeatProfile) {
  const QosLibrary lib = QosLibrary::LoadFastDdsXml(kQosFile);
  EXPECT_EQ(lib.path(), kQosFile);
  for (const QosProfile* p : {lib.Writer("heartbeat"), lib.Reader("heartbeat")}) {
    ASSERT_NE(p, nullptr);
    EXPECT_EQ(p->name, "heartbeat");
    EXPECT_EQ(p->reliability, QosProfile::Reliability::kReliable);
    EXPECT_EQ(p->durability, QosProfile::Durability::kTransientLocal);
    EXPECT_EQ(p->history, QosProfile::History::kKeepLast);
    EXPECT_EQ(p->depth, 1);
    ASSERT_TRUE(p->deadline.has_value());
    EXPECT_EQ(*p->deadline, std::chrono::nanoseconds(250ms));
    EXPECT_FALSE(p->lifespan.has_value());
    // no finite liveliness lease: Fast DDS 2.9's writer-liveliness protocol deadlocked a process
    // under kills and stops (qos/fastdds/groundcell.xml); health is the heartbeat deadline
    EXPECT_FALSE(p->lease_duration.has_value());
    EXPECT_EQ(p->max_samples, 128);
    EXPECT_EQ(p->max_instances, 128);
    EXPECT_EQ(p->max_samples_per_instance, 1);
  }
  EXPECT_FALSE(lib.Writer("heartbeat")->announcement_period.has_value());
  EXPECT_FALSE(lib.Reader("heartbeat")->announcement_period.has_value());
}

TEST(QosLibrary, OtherProfiles) {
  const QosLibrary lib = QosLibrary::LoadFastDdsXml(kQosFile);
  const QosProfile* instr = lib.Writer("instruction");
  ASSERT_NE(instr, nullptr);
  EXPECT_EQ(instr->durability, QosProfile::Durability::kTransientLocal);
  // the entry: kept until every reader has it, at most 100 (docs/qos.md, "Admission at the entry")
  EXPECT_EQ(instr->history, QosProfile::History::kKeepAll);
  EXPECT_EQ(instr->max_samples_per_instance, 100);
  EXPECT_EQ(lib.Writer("bench")->durability, QosProfile::Durability::kVolatile);
  // instructions and answers: the proposer's budget (250 ms) as deadline and as the reader's
  // lifespan; the writer keeps them for the turn (2 s)
  ASSERT_TRUE(instr->lifespan.has_value());
  EXPECT_EQ(*instr->lifespan, std::chrono::nanoseconds(2s));
  EXPECT_EQ(*lib.Reader("instruction")->lifespan, std::chrono::nanoseconds(250ms));
  ASSERT_TRUE(instr->deadline.has_value());
  EXPECT_EQ(*instr->deadline, std::chrono::nanoseconds(250ms));
  const QosProfile* playback = lib.Writer("playback");
  ASSERT_NE(playback, nullptr);
  EXPECT_EQ(*playback->lifespan, std::chrono::nanoseconds(30s));
  EXPECT_FALSE(playback->deadline.has_value());

  const QosProfile* scene = lib.Reader("scene");
  ASSERT_NE(scene, nullptr);
  EXPECT_EQ(scene->durability, QosProfile::Durability::kTransientLocal);
  EXPECT_EQ(scene->depth, 64);
  EXPECT_EQ(*scene->deadline, std::chrono::nanoseconds(1s));
  EXPECT_EQ(*scene->lifespan, std::chrono::nanoseconds(5s));

  EXPECT_EQ(lib.Writer("no_such_profile"), nullptr);
  EXPECT_EQ(lib.Reader("no_such_profile"), nullptr);
  EXPECT_TRUE(lib.HasParticipantProfile("groundcell.participant"));
  EXPECT_FALSE(lib.HasParticipantProfile("heartbeat"));
  // lease 3 s, announced every 0.5 s: a silent participant may be dropped 2.5 s after it fell silent
  ASSERT_TRUE(lib.ParticipantDroppedAfter("groundcell.participant"));
  EXPECT_EQ(*lib.ParticipantDroppedAfter("groundcell.participant"), std::chrono::nanoseconds(2500ms));
  EXPECT_FALSE(lib.ParticipantDroppedAfter("heartbeat"));
}

TEST(QosLibrary, EveryTopicHasWriterAndReaderProfiles) {
  const QosLibrary lib = QosLibrary::LoadFastDdsXml(kQosFile);
  ASSERT_EQ(AllTopics().size(), 22u);
  for (const TopicSpec* t : AllTopics()) {
    EXPECT_NE(lib.Writer(std::string(t->profile)), nullptr) << t->name;
    EXPECT_NE(lib.Reader(std::string(t->profile)), nullptr) << t->name;
    EXPECT_EQ(FindTopic(t->name), t);
  }
  EXPECT_EQ(FindTopic("gc/nope"), nullptr);
  EXPECT_EQ(lib.Names(), (std::vector<std::string>{"approval", "bench", "heartbeat", "instruction", "pipeline",
                                                   "pipeline.candidate", "pipeline.fresh", "pipeline.grounded",
                                                   "pipeline.intent", "pipeline.projected", "pipeline.proposal",
                                                   "playback", "scene", "security", "service_state", "verdict"}));
}

// Every other profile file in qos/fastdds/ (groundcell_shm.xml, groundcell_udpv4.xml...) differs
// from the default only in its participant and transports: its topic profiles are identical.
TEST(QosLibrary, OtherProfileFilesHaveIdenticalTopicProfiles) {
  const QosLibrary def = QosLibrary::LoadFastDdsXml(kQosFile);
  ASSERT_FALSE(def.Names().empty());
  std::vector<std::string> others;
  for (const auto& e : std::filesystem::directory_iterator(kSource + "/qos/fastdds")) {
    if (e.path().extension() == ".xml" && e.path() != std::filesystem::path(kQosFile)) others.push_back(e.path());
  }
  ASSERT_FALSE(others.empty()) << "no alternative profile file beside " << kQosFile;
  for (const std::string& file : others) {
    SCOPED_TRACE(file);
    const QosLibrary other = QosLibrary::LoadFastDdsXml(file);
    ASSERT_EQ(def.Names(), other.Names());
    for (const std::string& name : def.Names()) {
      ASSERT_NE(other.Writer(name), nullptr) << name;
      ASSERT_NE(other.Reader(name), nullptr) << name;
      EXPECT_TRUE(*def.Writer(name) == *other.Writer(name)) << "writer profile " << name << " differs";
      EXPECT_TRUE(*def.Reader(name) == *other.Reader(name)) << "reader profile " << name << " differs";
    }
    EXPECT_TRUE(other.HasParticipantProfile("groundcell.participant"));
    EXPECT_EQ(other.ParticipantDroppedAfter("groundcell.participant"), def.ParticipantDroppedAfter("groundcell.participant"));
  }
}

std::string Trim(const std::string& s) {
  const auto b = s.find_first_not_of(" \t\r\n");
  if (b == std::string::npos) return "";
  const auto e = s.find_last_not_of(" \t\r\n");
  return s.substr(b, e - b + 1);
}

TEST(TopicQosTable, MatchesDocsQosMd) {
  const std::string doc_path = kSource + "/docs/qos.md";
  std::ifstream in(doc_path);
  ASSERT_TRUE(in.good()) << doc_path
                         << " does not exist; it must hold the output of `groundcell topics --markdown` between "
                            "<!-- qos-table:begin --> and <!-- qos-table:end -->";
  std::stringstream ss;
  ss << in.rdbuf();
  const std::string doc = ss.str();
  const std::string begin_marker = "<!-- qos-table:begin -->";
  const std::string end_marker = "<!-- qos-table:end -->";
  const auto b = doc.find(begin_marker);
  ASSERT_NE(b, std::string::npos) << doc_path << " lacks the line " << begin_marker;
  const auto e = doc.find(end_marker, b);
  ASSERT_NE(e, std::string::npos) << doc_path << " lacks the line " << end_marker << " after " << begin_marker;
  const std::string in_doc = doc.substr(b + begin_marker.size(), e - b - begin_marker.size());

  const std::string table = TopicQosTable(QosLibrary::LoadFastDdsXml(kQosFile));
  EXPECT_EQ(Trim(in_doc), Trim(table)) << doc_path
                                       << " is out of date: regenerate its table with `groundcell topics --markdown`";
}

TEST(TopicQosTable, Content) {
  const std::string table = TopicQosTable(QosLibrary::LoadFastDdsXml(kQosFile));
  EXPECT_EQ(table.rfind("| topic | record | profile | reliability | durability | history | deadline | "
                        "lifespan (writer / reader) | publishers | why |\n|---|",
                        0),
            0u);
  // header, separator and one row per topic
  EXPECT_EQ(static_cast<size_t>(std::count(table.begin(), table.end(), '\n')), 2 + AllTopics().size());
  EXPECT_NE(table.find("| `gc/heartbeat` | Heartbeat | heartbeat | reliable | transient local | keep last 1 | 250 ms | "
                       "infinite | every service |"),
            std::string::npos)
      << table;
  EXPECT_NE(table.find("| `gc/instruction` | Instruction | instruction | reliable | transient local | keep all, at most 100 | "
                       "250 ms | 2 s / 250 ms | cli,suite_runner |"),
            std::string::npos)
      << table;
}

class QosXmlTest : public ::testing::Test {
 protected:
  std::string Write(const std::string& name, const std::string& text) { return scratch_.Write(name, text); }

  static ConfigError Expect(const std::function<void()>& f) { return testing::ExpectConfigError(f); }

  /** A profile file with one writer and one reader profile "p" whose <qos> body is `qos`. */
  std::string Profiles(const std::string& name, const std::string& qos, const std::string& topic = "") {
    return Write(name,
                 "<?xml version=\"1.0\" encoding=\"UTF-8\" ?>\n"
                 "<dds>\n"
                 "  <profiles>\n"
                 "    <data_writer profile_name=\"p\">\n"
                 "      <topic>" + topic + "</topic>\n"
                 "      <qos>\n" + qos +
                 "      </qos>\n"
                 "    </data_writer>\n"
                 "    <data_reader profile_name=\"p\">\n"
                 "      <qos><reliability><kind>RELIABLE</kind></reliability></qos>\n"
                 "    </data_reader>\n"
                 "  </profiles>\n"
                 "</dds>\n");
  }

  testing::ScratchDir scratch_{"gc_qos_test_"};
  const std::string dir_ = scratch_.path();
};

TEST_F(QosXmlTest, MinimalFileLoads) {
  const std::string f = Profiles("ok.xml",
                                 "        <reliability><kind>BEST_EFFORT</kind></reliability>\n"
                                 "        <deadline><period><sec>DURATION_INFINITY</sec></period></deadline>\n",
                                 "<historyQos><kind>KEEP_ALL</kind></historyQos>");
  const QosLibrary lib = QosLibrary::LoadFastDdsXml(f);
  ASSERT_NE(lib.Writer("p"), nullptr);
  EXPECT_EQ(lib.Writer("p")->reliability, QosProfile::Reliability::kBestEffort);
  EXPECT_EQ(lib.Writer("p")->history, QosProfile::History::kKeepAll);
  EXPECT_FALSE(lib.Writer("p")->deadline.has_value());
  EXPECT_EQ(lib.Reader("p")->reliability, QosProfile::Reliability::kReliable);
  EXPECT_EQ(lib.Names(), std::vector<std::string>{"p"});
}

TEST_F(QosXmlTest, MalformedXml) {
  const std::string f = Write("bad.xml",
                              "<?xml version=\"1.0\" ?>\n"
                              "<dds>\n"
                              "  <profiles>\n"
                              "    <data_writer profile_name=\"p\">\n"
                              "  </profiles>\n"
                              "</dds>\n");
  const ConfigError e = Expect([&] { QosLibrary::LoadFastDdsXml(f); });
  EXPECT_EQ(e.file(), f);
  EXPECT_GT(e.line(), 0);
  EXPECT_NE(std::string(e.what()).find("cannot load QoS profiles"), std::string::npos) << e.what();
}

TEST_F(QosXmlTest, MissingFile) {
  EXPECT_THROW(QosLibrary::LoadFastDdsXml(dir_ + "/absent.xml"), ConfigError);
}

TEST_F(QosXmlTest, UnsupportedPolicy) {
  const std::string f = Profiles("policy.xml",
                                 "        <reliability><kind>RELIABLE</kind></reliability>\n"
                                 "        <ownership><kind>EXCLUSIVE</kind></ownership>\n");
  const ConfigError e = Expect([&] { QosLibrary::LoadFastDdsXml(f); });
  EXPECT_EQ(e.file(), f);
  EXPECT_EQ(e.line(), 8);
  EXPECT_EQ(e.key(), "ownership");
  EXPECT_NE(std::string(e.what()).find("unsupported qos policy"), std::string::npos) << e.what();
}

TEST_F(QosXmlTest, BadValues) {
  ConfigError e = Expect([&] {
    QosLibrary::LoadFastDdsXml(Profiles("dur.xml", "        <durability><kind>PERSISTENT</kind></durability>\n"));
  });
  EXPECT_EQ(e.key(), "durability");
  EXPECT_NE(std::string(e.what()).find("PERSISTENT"), std::string::npos) << e.what();

  e = Expect([&] {
    QosLibrary::LoadFastDdsXml(
        Profiles("depth.xml", "", "<historyQos><kind>KEEP_LAST</kind><depth>ten</depth></historyQos>"));
  });
  EXPECT_EQ(e.key(), "depth");
  EXPECT_NE(std::string(e.what()).find("expected an integer, found 'ten'"), std::string::npos) << e.what();

  e = Expect([&] {
    QosLibrary::LoadFastDdsXml(Profiles(
        "limits.xml", "",
        "<historyQos><kind>KEEP_LAST</kind><depth>5</depth></historyQos>"
        "<resourceLimitsQos><max_samples_per_instance>2</max_samples_per_instance></resourceLimitsQos>"));
  });
  EXPECT_NE(std::string(e.what()).find("history depth exceeds max_samples_per_instance"), std::string::npos)
      << e.what();

  e = Expect([&] {
    QosLibrary::LoadFastDdsXml(
        Profiles("live.xml",
                 "        <liveliness><kind>AUTOMATIC</kind><lease_duration><sec>1</sec></lease_duration>"
                 "<announcement_period><sec>1</sec></announcement_period></liveliness>\n"));
  });
  EXPECT_NE(std::string(e.what()).find("announcement_period must be below lease_duration"), std::string::npos)
      << e.what();

  e = Expect([&] {
    QosLibrary::LoadFastDdsXml(
        Profiles("durfield.xml", "        <deadline><period><seconds>1</seconds></period></deadline>\n"));
  });
  EXPECT_EQ(e.key(), "seconds");
}

TEST_F(QosXmlTest, DuplicateProfile) {
  const std::string f = Write("dup.xml",
                              "<dds>\n"
                              "  <profiles>\n"
                              "    <data_writer profile_name=\"p\"/>\n"
                              "    <data_writer profile_name=\"p\"/>\n"
                              "  </profiles>\n"
                              "</dds>\n");
  const ConfigError e = Expect([&] { QosLibrary::LoadFastDdsXml(f); });
  EXPECT_EQ(e.line(), 4);
  EXPECT_NE(std::string(e.what()).find("duplicate profile 'p'"), std::string::npos) << e.what();
}

TEST_F(QosXmlTest, WrongRoot) {
  const std::string f = Write("root.xml", "<profiles/>\n");
  const ConfigError e = Expect([&] { QosLibrary::LoadFastDdsXml(f); });
  EXPECT_NE(std::string(e.what()).find("root element must be <dds>"), std::string::npos) << e.what();
}

TEST_F(QosXmlTest, TopicQosTableNeedsEveryProfile) {
  const QosLibrary lib = QosLibrary::LoadFastDdsXml(Profiles("few.xml", ""));
  try {
    TopicQosTable(lib);
    FAIL() << "expected Error";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("topic gc/instruction names profile 'instruction'"), std::string::npos)
        << e.what();
  }
}

TEST(FormatDuration, Values) {
  EXPECT_EQ(FormatDuration(std::nullopt), "infinite");
  EXPECT_EQ(FormatDuration(std::chrono::nanoseconds(250ms)), "250 ms");
  EXPECT_EQ(FormatDuration(std::chrono::nanoseconds(1s)), "1 s");
  EXPECT_EQ(FormatDuration(std::chrono::nanoseconds(30s)), "30 s");
  EXPECT_EQ(FormatDuration(std::chrono::nanoseconds(1500ms)), "1500 ms");
  EXPECT_EQ(FormatDuration(std::chrono::nanoseconds(1500us)), "1500 us");
  EXPECT_EQ(FormatDuration(std::chrono::nanoseconds(0)), "0 s");
  EXPECT_EQ(FormatDuration(std::chrono::nanoseconds(500)), "500 ns");
  EXPECT_EQ(FormatDuration(std::chrono::nanoseconds(1500)), "1500 ns");
}

}  // namespace
TEST(QosLibrary, FastDdsLoadsTheProfilesWithIntraprocessDeliveryOff) {
  // a write() that delivered to its own participant's readers inside the call deadlocked a service
  // (qos/fastdds/groundcell.xml); both profile files turn it off, and Fast DDS reads that setting
  // (one file per process: the other holds the same profile names, which Fast DDS refuses twice;
  // OtherProfileFilesHaveIdenticalTopicProfiles and the check below hold the other to the same)
  for (const char* file : {"groundcell.xml"}) {
    const std::string path = std::string(GC_SOURCE_DIR) + "/qos/fastdds/" + file;
    eprosima::fastrtps::xmlparser::XMLProfileManager::library_settings(
        eprosima::fastrtps::LibrarySettingsAttributes{});  // the default: full
    ASSERT_EQ(eprosima::fastdds::dds::DomainParticipantFactory::get_instance()->load_XML_profiles_file(path),
              eprosima::fastrtps::types::ReturnCode_t::RETCODE_OK)
        << path;
    EXPECT_EQ(eprosima::fastrtps::xmlparser::XMLProfileManager::library_settings().intraprocess_delivery,
              eprosima::fastrtps::INTRAPROCESS_OFF)
        << path;
  }
  std::ifstream udp(std::string(GC_SOURCE_DIR) + "/qos/fastdds/groundcell_udpv4.xml");
  const std::string text((std::istreambuf_iterator<char>(udp)), std::istreambuf_iterator<char>());
  EXPECT_NE(text.find("<intraprocess_delivery>OFF</intraprocess_delivery>"), std::string::npos);
}

}  // namespace groundcell
