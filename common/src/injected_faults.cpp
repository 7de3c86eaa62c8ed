#include "groundcell/injected_faults.hpp"

#include <filesystem>
#include <fstream>
#include <sstream>

#include <nlohmann/json.hpp>

#include "groundcell/error.hpp"
#include "groundcell/files.hpp"
#include "groundcell/run_paths.hpp"

namespace groundcell {

namespace {
constexpr int64_t kMaxDelayMs = 60000;
}

std::string InjectedFaultsFile(const std::string& run_dir, const std::string& service) {
  return ServiceStateDir(run_dir) + "/" + service + ".faults";
}

InjectedFaults ReadInjectedFaults(const std::string& path) {
  InjectedFaults f;
  std::ifstream in(path);
  if (!in) {
    if (!std::filesystem::exists(path)) return f;
    throw Error(path + ": cannot be read");
  }
  std::stringstream text;
  text << in.rdbuf();
  nlohmann::json j;
  try {
    j = nlohmann::json::parse(text.str());
  } catch (const nlohmann::json::exception& e) {
    throw Error(path + ": not JSON: " + e.what());
  }
  if (!j.is_object()) throw Error(path + ": expected an object such as {\"input_delay_ms\": 500}");
  for (const auto& [key, value] : j.items()) {
    if (key != "input_delay_ms") throw Error(path + ": unknown fault '" + key + "' (input_delay_ms)");
    if (!value.is_number_integer() || value.get<int64_t>() < 0 || value.get<int64_t>() > kMaxDelayMs) {
      throw Error(path + ": input_delay_ms: expected an integer from 0 to " + std::to_string(kMaxDelayMs));
    }
    f.input_delay_ms = value.get<int64_t>();
  }
  return f;
}

std::string ExecutionFaultsFile(const std::string& run_dir) { return ServiceStateDir(run_dir) + "/execution.faults"; }

std::map<std::string, ExecutionFault> ReadExecutionFaults(const std::string& path) {
  std::map<std::string, ExecutionFault> out;
  std::ifstream in(path);
  if (!in) {
    if (!std::filesystem::exists(path)) return out;
    throw Error(path + ": cannot be read");
  }
  std::stringstream text;
  text << in.rdbuf();
  const nlohmann::json j = nlohmann::json::parse(text.str(), nullptr, false);
  if (j.is_discarded() || !j.is_object()) {
    throw Error(path + ": expected an object of dialogues, such as {\"case-1\": {\"fail_step\": 3}}");
  }
  for (const auto& [dialogue, f] : j.items()) {
    if (!f.is_object()) throw Error(path + ": " + dialogue + ": expected an object");
    ExecutionFault e;
    for (const auto& [key, value] : f.items()) {
      if (!value.is_number_unsigned() || value.get<uint64_t>() < 1 || value.get<uint64_t>() > 8) {
        throw Error(path + ": " + dialogue + "." + key + ": expected a step from 1 to 8");
      }
      if (key == "fail_step") {
        e.fail_step = value.get<uint32_t>();
      } else if (key == "overrun_step") {
        e.overrun_step = value.get<uint32_t>();
      } else {
        throw Error(path + ": " + dialogue + ": unknown fault '" + key + "' (fail_step, overrun_step)");
      }
    }
    out[dialogue] = e;
  }
  return out;
}

void WriteExecutionFaults(const std::string& path, const std::map<std::string, ExecutionFault>& faults) {
  nlohmann::json j = nlohmann::json::object();
  for (const auto& [dialogue, f] : faults) {
    nlohmann::json e = nlohmann::json::object();
    if (f.fail_step != 0) e["fail_step"] = f.fail_step;
    if (f.overrun_step != 0) e["overrun_step"] = f.overrun_step;
    j[dialogue] = e;
  }
  std::filesystem::create_directories(std::filesystem::path(path).parent_path());
  WriteFileAtomic(path, j.dump() + "\n");
}

void WriteInjectedFaults(const std::string& path, const InjectedFaults& f) {
  if (f.input_delay_ms < 0 || f.input_delay_ms > kMaxDelayMs) {
    throw Error("input delay " + std::to_string(f.input_delay_ms) + " ms: expected 0 to " +
                std::to_string(kMaxDelayMs));
  }
  std::filesystem::create_directories(std::filesystem::path(path).parent_path());
  WriteFileAtomic(path, nlohmann::json{{"input_delay_ms", f.input_delay_ms}}.dump() + "\n");
}

}  // namespace groundcell
