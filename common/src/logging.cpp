#include "groundcell/logging.hpp"

#include <spdlog/sinks/basic_file_sink.h>
#include <spdlog/sinks/stdout_sinks.h>

#include <chrono>
#include <ctime>
#include <filesystem>

#include <nlohmann/json.hpp>

namespace groundcell {

namespace {

/** One JSON object per line: {"ts","level","service","msg"}; the message is escaped properly. */
class JsonLineFormatter : public spdlog::formatter {
 public:
  explicit JsonLineFormatter(std::string service) : service_(std::move(service)) {}

  void format(const spdlog::details::log_msg& msg, spdlog::memory_buf_t& dest) override {
    const auto tp = msg.time;
    const std::time_t secs = std::chrono::system_clock::to_time_t(tp);
    const auto ms = std::chrono::duration_cast<std::chrono::milliseconds>(tp.time_since_epoch()).count() % 1000;
    std::tm tm{};
    gmtime_r(&secs, &tm);
    char ts[40];
    std::snprintf(ts, sizeof ts, "%04d-%02d-%02dT%02d:%02d:%02d.%03lldZ", tm.tm_year + 1900, tm.tm_mon + 1,
                  tm.tm_mday, tm.tm_hour, tm.tm_min, tm.tm_sec, static_cast<long long>(ms));
    nlohmann::ordered_json j;
    j["ts"] = ts;
    const auto level = spdlog::level::to_string_view(msg.level);
    j["level"] = std::string(level.data(), level.size());
    j["service"] = service_;
    j["msg"] = std::string(msg.payload.data(), msg.payload.size());
    const std::string line = j.dump(-1, ' ', false, nlohmann::json::error_handler_t::replace) + "\n";
    dest.append(line.data(), line.data() + line.size());
  }

  std::unique_ptr<spdlog::formatter> clone() const override {
    return std::make_unique<JsonLineFormatter>(service_);
  }

 private:
  std::string service_;
};

}  // namespace

std::shared_ptr<spdlog::logger> MakeJsonLogger(const std::string& service, const std::string& file) {
  std::filesystem::create_directories(std::filesystem::path(file).parent_path());
  auto file_sink = std::make_shared<spdlog::sinks::basic_file_sink_mt>(file, false);
  file_sink->set_formatter(std::make_unique<JsonLineFormatter>(service));
  auto err_sink = std::make_shared<spdlog::sinks::stderr_sink_mt>();
  err_sink->set_formatter(std::make_unique<JsonLineFormatter>(service));
  err_sink->set_level(spdlog::level::warn);
  auto logger = std::make_shared<spdlog::logger>(service, spdlog::sinks_init_list{file_sink, err_sink});
  logger->set_level(spdlog::level::info);
  logger->flush_on(spdlog::level::info);
  return logger;
}

std::shared_ptr<spdlog::logger> MakeStderrJsonLogger(const std::string& service) {
  auto err_sink = std::make_shared<spdlog::sinks::stderr_sink_mt>();
  err_sink->set_formatter(std::make_unique<JsonLineFormatter>(service));
  auto logger = std::make_shared<spdlog::logger>(service, err_sink);
  logger->set_level(spdlog::level::info);
  return logger;
}

}  // namespace groundcell
