#include "groundcell/run_paths.hpp"

#include <unistd.h>

#include <cstdlib>

#include "groundcell/error.hpp"

namespace groundcell {

int DefaultDomain() {
  const char* env = std::getenv("GROUNDCELL_DOMAIN");
  if (env == nullptr || *env == '\0') return 0;
  char* end = nullptr;
  const long v = std::strtol(env, &end, 10);
  if (*end != '\0' || v < 0 || v > 232) {
    throw Error(std::string("GROUNDCELL_DOMAIN must be a DDS domain ID 0..232, not '") + env + "'");
  }
  return static_cast<int>(v);
}

std::string DefaultRunDir(int domain) {
  const char* env = std::getenv("GROUNDCELL_RUN_DIR");
  if (env != nullptr && *env != '\0') return env;
  return "/tmp/groundcell-" + std::to_string(::getuid()) + "/domain-" + std::to_string(domain);
}

std::string ServiceStateDir(const std::string& run_dir) { return run_dir + "/state"; }

std::string AnsweredJournalFile(const std::string& run_dir, const std::string& service) {
  return ServiceStateDir(run_dir) + "/" + service + ".answered";
}

}  // namespace groundcell
