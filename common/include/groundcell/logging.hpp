// JSON-lines logging: one object per line {"ts","level","service","msg"}, to a per-service file.
#pragma once

#include <memory>
#include <string>

#include <spdlog/spdlog.h>

namespace groundcell {

/** A logger writing JSON lines to `file` (created with its directory); warnings also to stderr. */
std::shared_ptr<spdlog::logger> MakeJsonLogger(const std::string& service, const std::string& file);
/** A logger writing JSON lines to stderr only (tools, tests). */
std::shared_ptr<spdlog::logger> MakeStderrJsonLogger(const std::string& service);

}  // namespace groundcell
