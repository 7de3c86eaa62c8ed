#include "groundcell/yaml_config.hpp"

#include <gtest/gtest.h>

#include <functional>
#include <string>

#include "support/expect_error.hpp"
#include "support/scratch_dir.hpp"

namespace groundcell {
namespace {

class YamlConfigTest : public ::testing::Test {
 protected:
  std::string Write(const std::string& name, const std::string& text) { return scratch_.Write(name, text); }

  static ConfigError Expect(const std::function<void()>& f) { return testing::ExpectConfigError(f); }

  testing::ScratchDir scratch_{"gc_yaml_test_"};
  const std::string dir_ = scratch_.path();
};

TEST_F(YamlConfigTest, ReadsTypedValues) {
  const std::string f = Write("ok.yaml",
                              "name: cell-a\n"
                              "count: 12\n"
                              "ratio: 0.25\n"
                              "enabled: true\n"
                              "tags: [a, b]\n"
                              "weights: [1, 2.5]\n");
  YamlMap m(LoadYamlFile(f), f, "");
  EXPECT_EQ(m.String("name"), "cell-a");
  EXPECT_EQ(m.Int("count"), 12);
  EXPECT_DOUBLE_EQ(m.Number("ratio"), 0.25);
  EXPECT_TRUE(m.Bool("enabled"));
  EXPECT_EQ(m.StringList("tags"), (std::vector<std::string>{"a", "b"}));
  EXPECT_EQ(m.NumberList("weights"), (std::vector<double>{1.0, 2.5}));
  EXPECT_FALSE(m.OptString("absent").has_value());
  EXPECT_FALSE(m.OptNumber("absent2").has_value());
  EXPECT_EQ(m.Keys(), (std::vector<std::string>{"name", "count", "ratio", "enabled", "tags", "weights"}));
  EXPECT_NO_THROW(m.Finish());
}

TEST_F(YamlConfigTest, UnknownKeyOnFinish) {
  const std::string f = Write("unknown.yaml",
                              "name: a\n"
                              "colour: red\n");
  YamlMap m(LoadYamlFile(f), f, "");
  EXPECT_EQ(m.String("name"), "a");
  const ConfigError e = Expect([&] { m.Finish(); });
  EXPECT_EQ(e.file(), f);
  EXPECT_EQ(e.line(), 2);
  EXPECT_EQ(e.key(), "colour");
  EXPECT_EQ(std::string(e.what()), f + ":2: 'colour': unknown key");
}

TEST_F(YamlConfigTest, DuplicateKey) {
  const std::string f = Write("dup.yaml",
                              "a: 1\n"
                              "b: 2\n"
                              "a: 3\n");
  const ConfigError e = Expect([&] { YamlMap m(LoadYamlFile(f), f, ""); });
  EXPECT_EQ(e.line(), 3);
  EXPECT_EQ(e.key(), "a");
  EXPECT_NE(std::string(e.what()).find("duplicate key"), std::string::npos) << e.what();
  EXPECT_NE(std::string(e.what()).find(f + ":3:"), std::string::npos) << e.what();
}

TEST_F(YamlConfigTest, MissingRequiredKey) {
  const std::string f = Write("missing.yaml",
                              "a: 1\n"
                              "b: 2\n");
  YamlMap m(LoadYamlFile(f), f, "");
  const ConfigError e = Expect([&] { m.String("name"); });
  EXPECT_EQ(e.file(), f);
  EXPECT_EQ(e.line(), 1);
  EXPECT_EQ(e.key(), "name");
  EXPECT_NE(std::string(e.what()).find("required key is missing"), std::string::npos) << e.what();
}

TEST_F(YamlConfigTest, WrongType) {
  const std::string f = Write("type.yaml",
                              "name: a\n"
                              "count: twelve\n"
                              "quoted: \"12\"\n"
                              "ratio: [1]\n"
                              "whole: 1.5\n"
                              "flag: yes\n"
                              "label: {x: 1}\n");
  YamlMap m(LoadYamlFile(f), f, "");
  ConfigError e = Expect([&] { m.Number("count"); });
  EXPECT_EQ(e.line(), 2);
  EXPECT_EQ(e.key(), "count");
  EXPECT_NE(std::string(e.what()).find("expected a number, found 'twelve'"), std::string::npos) << e.what();

  e = Expect([&] { m.Number("quoted"); });  // a quoted scalar is a string
  EXPECT_EQ(e.line(), 3);

  e = Expect([&] { m.Number("ratio"); });
  EXPECT_EQ(e.line(), 4);
  EXPECT_NE(std::string(e.what()).find("a list"), std::string::npos) << e.what();

  e = Expect([&] { m.Int("whole"); });
  EXPECT_EQ(e.line(), 5);
  EXPECT_NE(std::string(e.what()).find("expected an integer"), std::string::npos) << e.what();

  e = Expect([&] { m.Bool("flag"); });
  EXPECT_EQ(e.line(), 6);
  EXPECT_NE(std::string(e.what()).find("expected true or false"), std::string::npos) << e.what();

  e = Expect([&] { m.String("label"); });
  EXPECT_EQ(e.line(), 7);
  EXPECT_NE(std::string(e.what()).find("expected a string, found a mapping"), std::string::npos) << e.what();
}

TEST_F(YamlConfigTest, QuantityNeedsAUnit) {
  const std::string f = Write("unit.yaml",
                              "name: a\n"
                              "reach: 15\n"
                              "reach_text: \"15\"\n");
  YamlMap m(LoadYamlFile(f), f, "");
  ConfigError e = Expect([&] { m.Quantity("reach", Dimension::kLength); });
  EXPECT_EQ(e.line(), 2);
  EXPECT_EQ(e.key(), "reach");
  EXPECT_NE(std::string(e.what()).find("missing unit"), std::string::npos) << e.what();
  e = Expect([&] { m.Quantity("reach_text", Dimension::kLength); });
  EXPECT_EQ(e.line(), 3);
  EXPECT_NE(std::string(e.what()).find("missing unit"), std::string::npos) << e.what();
}

TEST_F(YamlConfigTest, UnitSuffixAcceptsBareNumbers) {
  const std::string f = Write("suffix.yaml",
                              "reach_mm: 15\n"
                              "gap_cm: 2\n"
                              "timeout_s: 2.5\n"
                              "period_ms: 250\n"
                              "tilt_deg: 180\n"
                              "height_m: 1.25\n"
                              "wrong_s: 4\n");
  YamlMap m(LoadYamlFile(f), f, "");
  EXPECT_DOUBLE_EQ(m.Quantity("reach_mm", Dimension::kLength), 0.015);
  EXPECT_DOUBLE_EQ(m.Quantity("gap_cm", Dimension::kLength), 0.02);
  EXPECT_DOUBLE_EQ(m.Quantity("timeout_s", Dimension::kTime), 2.5);
  EXPECT_DOUBLE_EQ(m.Quantity("period_ms", Dimension::kTime), 0.25);
  EXPECT_DOUBLE_EQ(m.Quantity("tilt_deg", Dimension::kAngle), kPi);
  EXPECT_DOUBLE_EQ(m.Quantity("height_m", Dimension::kLength), 1.25);
  const ConfigError e = Expect([&] { m.Quantity("wrong_s", Dimension::kLength); });
  EXPECT_EQ(e.line(), 7);
  EXPECT_EQ(e.key(), "wrong_s");
}

TEST_F(YamlConfigTest, NonFiniteQuantityRejected) {
  const std::string f = Write("nan.yaml",
                              "reach_mm: .nan\n"
                              "timeout_s: .inf\n"
                              "gap: .nan\n");
  YamlMap m(LoadYamlFile(f), f, "");
  ConfigError e = Expect([&] { m.Quantity("reach_mm", Dimension::kLength); });
  EXPECT_EQ(e.line(), 1);
  EXPECT_NE(std::string(e.what()).find("not a finite number"), std::string::npos) << e.what();
  e = Expect([&] { m.Quantity("timeout_s", Dimension::kTime); });
  EXPECT_EQ(e.line(), 2);
  e = Expect([&] { m.Quantity("gap", Dimension::kLength, UNIT_MILLIMETRE); });
  EXPECT_EQ(e.line(), 3);
}

TEST_F(YamlConfigTest, BareUnitArgument) {
  const std::string f = Write("bare.yaml", "reach: 20\n");
  YamlMap m(LoadYamlFile(f), f, "");
  EXPECT_DOUBLE_EQ(m.Quantity("reach", Dimension::kLength, UNIT_MILLIMETRE), 0.02);
}

TEST_F(YamlConfigTest, QuantityText) {
  const std::string f = Write("qty.yaml",
                              "reach: 15 mm\n"
                              "timeout: 500 ms\n"
                              "turn: 90 deg\n"
                              "force: 20 N\n"
                              "bad: 5 s\n"
                              "junk: 5 furlongs\n");
  YamlMap m(LoadYamlFile(f), f, "");
  EXPECT_DOUBLE_EQ(m.Quantity("reach", Dimension::kLength), 0.015);
  EXPECT_DOUBLE_EQ(m.Quantity("timeout", Dimension::kTime), 0.5);
  EXPECT_DOUBLE_EQ(m.Quantity("turn", Dimension::kAngle), kPi / 2.0);
  EXPECT_DOUBLE_EQ(m.Quantity("force", Dimension::kForce), 20.0);
  EXPECT_FALSE(m.OptQuantity("absent", Dimension::kLength).has_value());
  ConfigError e = Expect([&] { m.Quantity("bad", Dimension::kLength); });
  EXPECT_EQ(e.line(), 5);
  EXPECT_EQ(e.key(), "bad");
  EXPECT_NE(std::string(e.what()).find("is not a length"), std::string::npos) << e.what();
  e = Expect([&] { m.Quantity("junk", Dimension::kLength); });
  EXPECT_EQ(e.line(), 6);
  EXPECT_NE(std::string(e.what()).find("'5 furlongs'"), std::string::npos) << e.what();
}

TEST_F(YamlConfigTest, SyntaxErrorNamesItsLine) {
  const std::string f = Write("syntax.yaml",
                              "a: 1\n"
                              "b: 2\n"
                              "  c: 3\n"
                              "d: 4\n");
  const ConfigError e = Expect([&] { LoadYamlFile(f); });
  EXPECT_EQ(e.file(), f);
  EXPECT_EQ(e.line(), 3);
  EXPECT_NE(std::string(e.what()).find(f + ":3: YAML syntax error"), std::string::npos) << e.what();

  const std::string g = Write("syntax2.yaml",
                              "a: 1\n"
                              "b: [1, 2}\n"
                              "c: 3\n");
  const ConfigError e2 = Expect([&] { LoadYamlFile(g); });
  EXPECT_EQ(e2.line(), 2);
  EXPECT_NE(std::string(e2.what()).find("YAML syntax error"), std::string::npos) << e2.what();
}

TEST_F(YamlConfigTest, EmptyFile) {
  const std::string f = Write("empty.yaml", "# nothing here\n");
  const ConfigError e = Expect([&] { LoadYamlFile(f); });
  EXPECT_NE(std::string(e.what()).find("empty"), std::string::npos) << e.what();
}

TEST_F(YamlConfigTest, MissingFileIsError) {
  const std::string f = dir_ + "/does_not_exist.yaml";
  try {
    LoadYamlFile(f);
    FAIL() << "expected Error";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find(f), std::string::npos) << e.what();
  }
}

TEST_F(YamlConfigTest, NestedMapPaths) {
  const std::string f = Write("nested.yaml",
                              "cell:\n"
                              "  robot:\n"
                              "    reach: 15\n"
                              "    name: arm\n");
  YamlMap root(LoadYamlFile(f), f, "");
  YamlMap cell = root.Map("cell");
  EXPECT_EQ(cell.path(), "cell");
  YamlMap robot = cell.Map("robot");
  EXPECT_EQ(robot.path(), "cell.robot");
  EXPECT_EQ(robot.String("name"), "arm");
  const ConfigError e = Expect([&] { robot.Quantity("reach", Dimension::kLength); });
  EXPECT_EQ(e.line(), 3);
  EXPECT_EQ(e.key(), "cell.robot.reach");
  EXPECT_NE(std::string(e.what()).find(f + ":3: 'cell.robot.reach': missing unit"), std::string::npos) << e.what();
  EXPECT_FALSE(root.OptMap("absent").has_value());

  const ConfigError e2 = Expect([&] { root.Map("absent_required"); });
  EXPECT_EQ(e2.key(), "absent_required");
  const ConfigError e3 = Expect([&] { robot.Map("name"); });
  EXPECT_EQ(e3.key(), "cell.robot.name");
  EXPECT_EQ(e3.line(), 4);
}

TEST_F(YamlConfigTest, MapListPaths) {
  const std::string f = Write("list.yaml",
                              "services:\n"
                              "  - name: a\n"
                              "    exec: x\n"
                              "  - exec: y\n"
                              "    extra: 1\n");
  YamlMap root(LoadYamlFile(f), f, "");
  std::vector<YamlMap> list = root.MapList("services");
  ASSERT_EQ(list.size(), 2u);
  EXPECT_EQ(list[0].path(), "services[0]");
  EXPECT_EQ(list[1].path(), "services[1]");
  EXPECT_EQ(list[0].String("name"), "a");
  ConfigError e = Expect([&] { list[1].String("name"); });
  EXPECT_EQ(e.key(), "services[1].name");
  EXPECT_EQ(e.line(), 4);
  EXPECT_EQ(list[1].String("exec"), "y");
  e = Expect([&] { list[1].Finish(); });
  EXPECT_EQ(e.key(), "services[1].extra");
  EXPECT_EQ(e.line(), 5);
}

TEST_F(YamlConfigTest, ListElementErrors) {
  const std::string f = Write("elems.yaml",
                              "tags:\n"
                              "  - a\n"
                              "  - [b]\n"
                              "nums: [1, x]\n"
                              "maps: [1]\n");
  YamlMap root(LoadYamlFile(f), f, "");
  ConfigError e = Expect([&] { root.StringList("tags"); });
  EXPECT_EQ(e.key(), "tags[1]");
  EXPECT_EQ(e.line(), 3);
  e = Expect([&] { root.NumberList("nums"); });
  EXPECT_EQ(e.key(), "nums[1]");
  EXPECT_EQ(e.line(), 4);
  e = Expect([&] { root.MapList("maps"); });
  EXPECT_EQ(e.key(), "maps[0]");
  EXPECT_NE(std::string(e.what()).find("expected a mapping"), std::string::npos) << e.what();
}

TEST_F(YamlConfigTest, RootMustBeAMapping) {
  const std::string f = Write("list_root.yaml", "- a\n- b\n");
  const ConfigError e = Expect([&] { YamlMap m(LoadYamlFile(f), f, ""); });
  EXPECT_EQ(e.line(), 1);
  EXPECT_NE(std::string(e.what()).find("expected a mapping, found a list"), std::string::npos) << e.what();
}

}  // namespace
}  // namespace groundcell
