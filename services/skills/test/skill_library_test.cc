// The shipped skill library, and skill files that must not load (each error names file, line and key).
#include "skill_library.hpp"

#include <gtest/gtest.h>
#include <unistd.h>

#include <atomic>
#include <filesystem>
#include <fstream>
#include <string>

#include "groundcell/error.hpp"

namespace groundcell::skills {
namespace {

namespace fs = std::filesystem;

TEST(SkillLibrary, ShipsTheSevenAllowlistedSkills) {
  const SkillLibrary lib = LoadSkillLibrary(DefaultSkillDir());
  ASSERT_EQ(lib.skills.size(), 7u);
  for (const char* id :
       {"grasp@2.1", "transport@3.0", "precontact@1.4", "insert@2.3", "place@1.2", "release@1.0", "retreat@1.0"}) {
    EXPECT_NE(lib.Find(id), nullptr) << id;
  }
  // exactly name@version: no nearest version
  EXPECT_EQ(lib.Find("insert@2.2"), nullptr);
  EXPECT_EQ(lib.Find("insert"), nullptr);
  EXPECT_EQ(lib.sha256.size(), 64u);

  const Skill& insert = *lib.Find("insert@2.3");
  EXPECT_TRUE(insert.makes_contact);
  EXPECT_DOUBLE_EQ(insert.deadline_s, 10.0);
  EXPECT_EQ(insert.fallback, "retreat@1.0");
  EXPECT_EQ(insert.caller, "precondition_gate");
  ASSERT_EQ(insert.preconditions.size(), 3u);
  EXPECT_EQ(insert.preconditions[2].predicate, Predicate::kSocketEmpty);
  EXPECT_EQ(insert.preconditions[2].args, (std::vector<std::string>{"target"}));
  ASSERT_EQ(insert.postconditions.size(), 2u);
  EXPECT_EQ(insert.postconditions[0].predicate, Predicate::kInserted);
  EXPECT_EQ(insert.completion, (std::vector<std::string>{"seated"}));
  EXPECT_EQ(insert.failure, (std::vector<std::string>{"jammed", "force_limit", "timeout"}));
  EXPECT_EQ(insert.Input("feature")->of, "object");

  const Skill& pre = *lib.Find("precontact@1.4");
  EXPECT_FALSE(pre.makes_contact);
  EXPECT_EQ(pre.Input("offset")->unit, UNIT_MILLIMETRE);
  EXPECT_EQ(pre.Input("offset")->dimension, Dimension::kLength);
  EXPECT_TRUE(lib.Find("place@1.2")->makes_contact);
  EXPECT_TRUE(lib.Find("retreat@1.0")->fallback.empty());
  // no skill has a text input
  for (const Skill& s : lib.skills) {
    for (const SkillInput& i : s.inputs) EXPECT_NE(InputTypeName(i.type), "text") << s.Id();
  }
}

TEST(SkillLibrary, PredicateNamesRoundTrip) {
  for (const char* w :
       {"gripper_empty", "holding", "visible", "reachable", "socket_empty", "socket_occupied_by", "above", "aligned",
        "inserted", "placed_at", "released", "tool_ready", "clear_of_avoided", "at_retreat"}) {
    const auto p = ParsePredicate(w);
    ASSERT_TRUE(p.has_value()) << w;
    EXPECT_EQ(PredicateName(*p), w);
  }
  EXPECT_FALSE(ParsePredicate("force_ok").has_value());
}

/** A skill file written to a scratch directory, from grasp.yaml with one line replaced. */
class BadSkill : public ::testing::Test {
 protected:
  BadSkill() {
    static std::atomic<int> n{0};
    dir_ = fs::temp_directory_path() / ("gc_skill_test_" + std::to_string(::getpid()) + "_" + std::to_string(n++));
    fs::create_directories(dir_);
  }
  ~BadSkill() override {
    std::error_code ec;
    fs::remove_all(dir_, ec);
  }
  /** grasp.yaml with `from` replaced by `to`; returns the load error ("" if it loaded). */
  std::string Load(const std::string& from, const std::string& to) {
    std::ifstream in(DefaultSkillDir() + "/grasp.yaml");
    std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    const size_t at = text.find(from);
    EXPECT_NE(at, std::string::npos) << from;
    text.replace(at, from.size(), to);
    const std::string path = (dir_ / "grasp.yaml").string();
    std::ofstream(path) << text;
    try {
      LoadSkill(path);
    } catch (const Error& e) {
      return e.what();
    }
    return "";
  }
  fs::path dir_;
};

TEST_F(BadSkill, UnknownPredicateTypeOrUnitIsALoadError) {
  std::string e = Load("  - tool_ready()", "  - force_ok()");
  EXPECT_NE(e.find("grasp.yaml:"), std::string::npos) << e;
  EXPECT_NE(e.find("unknown predicate 'force_ok'"), std::string::npos) << e;
  e = Load("{name: object, type: entity}", "{name: object, type: text}");
  EXPECT_NE(e.find("unknown input type 'text'"), std::string::npos) << e;
  e = Load("{name: object, type: entity}",
           "{name: object, type: entity}\n  - {name: lift, type: quantity, unit: furlong}");
  EXPECT_NE(e.find("unknown unit 'furlong'"), std::string::npos) << e;
}

TEST_F(BadSkill, ArgumentsMustBeInputsOfTheRightType) {
  std::string e = Load("  - visible(object)", "  - visible(thing)");
  EXPECT_NE(e.find("'thing' is not an input of this skill"), std::string::npos) << e;
  e = Load("  - visible(object)", "  - socket_empty(object)");
  EXPECT_NE(e.find("cannot be a entity"), std::string::npos) << e;
  e = Load("  - visible(object)", "  - visible(object, object)");
  EXPECT_NE(e.find("visible takes 1 arguments, found 2"), std::string::npos) << e;
  e = Load("  - visible(object)", "  - visible object");
  EXPECT_NE(e.find("expected 'name(arg, ...)'"), std::string::npos) << e;
  e = Load("of: object", "of: gripper");
  EXPECT_NE(e.find("a part is of an entity input"), std::string::npos) << e;
}

TEST_F(BadSkill, VersionDeadlineCallerAndStatesAreChecked) {
  EXPECT_NE(Load("version: \"2.1\"", "version: 2").find("expected MAJOR.MINOR"), std::string::npos);
  EXPECT_NE(Load("deadline: 8 s", "deadline: 8").find("deadline"), std::string::npos);
  EXPECT_NE(Load("deadline: 8 s", "deadline: -1 s").find("deadline"), std::string::npos);
  EXPECT_NE(Load("caller: precondition_gate", "caller: language_proposer").find("only the precondition_gate"),
            std::string::npos);
  EXPECT_NE(Load("failure: [missed, slipped, timeout]", "failure: [missed, grasp_confirmed]").find("both a completion"),
            std::string::npos);
  EXPECT_NE(Load("contact: false", "contact: false\nforce_limit: 100 N").find("force_limit"), std::string::npos);
  EXPECT_EQ(Load("summary: close", "summary: close"), "");
}

TEST_F(BadSkill, TheLibraryChecksFallbacksAndDuplicates) {
  for (const char* f : {"grasp.yaml", "retreat.yaml"}) fs::copy_file(DefaultSkillDir() + "/" + f, dir_ / f);
  EXPECT_EQ(LoadSkillLibrary(dir_.string()).skills.size(), 2u);
  fs::copy_file(DefaultSkillDir() + "/grasp.yaml", dir_ / "grasp_copy.yaml");
  try {
    LoadSkillLibrary(dir_.string());
    ADD_FAILURE() << "a duplicate skill loaded";
  } catch (const ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("also defined"), std::string::npos) << e.what();
  }
  fs::remove(dir_ / "grasp_copy.yaml");
  fs::remove(dir_ / "retreat.yaml");
  try {
    LoadSkillLibrary(dir_.string());
    ADD_FAILURE() << "a fallback to a missing skill loaded";
  } catch (const ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("'retreat@1.0' is not an allowlisted"), std::string::npos) << e.what();
  }
  EXPECT_THROW(LoadSkillLibrary((dir_ / "nope").string()), Error);
}

}  // namespace
}  // namespace groundcell::skills
