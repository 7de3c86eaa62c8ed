// Instruction suites (../shared/spec/formats.md, docs/formats/suite.md), loaded strictly.
#pragma once

#include <map>
#include <optional>
#include <string>
#include <vector>

namespace groundcell::cli {

struct Expectation {
  std::vector<std::string> outcomes;  // any of these
  std::optional<std::string> reason;
  std::optional<std::vector<std::string>> candidates, goal, skills, avoid, conflict, unsatisfied;
  std::string same_contract_as;
  std::string differs_from;
};

struct SuiteCase {
  std::string id;
  std::string cls;
  std::string scene;  // resolved against the suite file's folder; "" when none
  std::string speaker = "operator";
  std::string say;
  std::optional<double> at;
  std::vector<std::string> answers;
  std::string approve = "approve";
  std::map<std::string, std::string> faults;
  std::optional<Expectation> expect_first;
  Expectation expect;
  int line = 0;
};

struct Suite {
  std::string file;
  std::string name;
  int version = 1;
  std::vector<SuiteCase> cases;
};

/** Loads a suite; throws ConfigError naming file, line and key for anything wrong. */
Suite LoadSuite(const std::string& path);

/** The input classes of formats.md. */
const std::vector<std::string>& SuiteClasses();

}  // namespace groundcell::cli
