#include "groundcell/spans.hpp"

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <map>
#include <mutex>
#include <vector>

#include <nlohmann/json.hpp>

namespace groundcell::spans {

namespace detail {
std::atomic<bool> g_enabled{std::getenv("GROUNDCELL_SPANS") != nullptr && std::getenv("GROUNDCELL_SPANS")[0] != '\0'};
}

namespace {

struct Samples {
  std::vector<int64_t> ns;
  uint64_t count = 0;  // all recorded, also those past kMaxSamples
  long double sum_ns = 0;
};

std::mutex& Mu() {
  static std::mutex mu;
  return mu;
}
std::map<std::string, Samples, std::less<>>& Table() {
  static auto* table = new std::map<std::string, Samples, std::less<>>();  // outlives static destructors
  return *table;
}

double Percentile(const std::vector<int64_t>& sorted, double q) {
  if (sorted.empty()) return 0;
  const size_t i = std::min(sorted.size() - 1, static_cast<size_t>(q * static_cast<double>(sorted.size())));
  return static_cast<double>(sorted[i]) / 1000.0;
}

}  // namespace

void Enable() { detail::g_enabled.store(true, std::memory_order_relaxed); }

void Record(std::string_view name, int64_t ns) {
  if (!Enabled()) return;
  std::lock_guard<std::mutex> lock(Mu());
  auto& table = Table();
  auto it = table.find(name);
  if (it == table.end()) it = table.emplace(std::string(name), Samples{}).first;
  Samples& s = it->second;
  ns = std::max<int64_t>(ns, 0);
  ++s.count;
  s.sum_ns += static_cast<long double>(ns);
  if (s.ns.size() < kMaxSamples) s.ns.push_back(ns);
}

std::string SummaryJson() {
  nlohmann::json out = nlohmann::json::object();
  std::lock_guard<std::mutex> lock(Mu());
  for (const auto& [name, s] : Table()) {
    std::vector<int64_t> sorted = s.ns;
    std::sort(sorted.begin(), sorted.end());
    out[name] = {{"count", s.count},
                 {"mean_us", s.count == 0 ? 0.0 : static_cast<double>(s.sum_ns / s.count) / 1000.0},
                 {"p50_us", Percentile(sorted, 0.50)},
                 {"p95_us", Percentile(sorted, 0.95)},
                 {"p99_us", Percentile(sorted, 0.99)},
                 {"max_us", sorted.empty() ? 0.0 : static_cast<double>(sorted.back()) / 1000.0}};
  }
  return out.dump(1);
}

std::string Dump(const std::string& service) {
  if (!Enabled()) return "";
  const char* dir = std::getenv("GROUNDCELL_SPANS");
  if (dir == nullptr || dir[0] == '\0') return "GROUNDCELL_SPANS is not set: nowhere to write the spans";
  const std::string path = std::string(dir) + "/" + service + ".spans.json";
  const std::string tmp = path + ".tmp";
  const std::string text = SummaryJson();
  std::FILE* f = std::fopen(tmp.c_str(), "w");
  if (f == nullptr) return tmp + ": cannot be written";
  const bool ok = std::fwrite(text.data(), 1, text.size(), f) == text.size();
  if (std::fclose(f) != 0 || !ok) {
    std::remove(tmp.c_str());
    return tmp + ": short write";
  }
  if (std::rename(tmp.c_str(), path.c_str()) != 0) {
    std::remove(tmp.c_str());
    return path + ": cannot be renamed into place";
  }
  return "";
}

}  // namespace groundcell::spans
