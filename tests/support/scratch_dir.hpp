// A fresh directory under /tmp for one test, removed with everything in it when the test ends.
#pragma once

#include <stdlib.h>

#include <filesystem>
#include <fstream>
#include <stdexcept>
#include <string>

namespace groundcell::testing {

/** A unique directory /tmp/<prefix>XXXXXX made by mkdtemp; removed recursively on destruction
 *  (kept when the environment has GC_KEEP_SCRATCH, to read a failed test's logs). */
class ScratchDir {
 public:
  /** Creates the directory; throws std::runtime_error if mkdtemp fails. */
  explicit ScratchDir(const std::string& prefix) {
    std::string tmpl = "/tmp/" + prefix + "XXXXXX";
    if (::mkdtemp(tmpl.data()) == nullptr) throw std::runtime_error("mkdtemp failed for " + tmpl);
    path_ = tmpl;
  }
  /** Removes the directory and everything in it, unless GC_KEEP_SCRATCH is set (for debugging). */
  ~ScratchDir() {
    if (::getenv("GC_KEEP_SCRATCH") != nullptr) return;
    std::error_code ec;
    std::filesystem::remove_all(path_, ec);
  }
  ScratchDir(const ScratchDir&) = delete;
  ScratchDir& operator=(const ScratchDir&) = delete;

  /** Full path of the directory, without a trailing slash. */
  const std::string& path() const { return path_; }

  /** Writes `text` to path()/relative_name, creating parent directories; returns the file's path. */
  std::string Write(const std::string& relative_name, const std::string& text) const {
    const std::filesystem::path file = std::filesystem::path(path_) / relative_name;
    std::filesystem::create_directories(file.parent_path());
    std::ofstream(file) << text;
    return file.string();
  }

 private:
  std::string path_;
};

}  // namespace groundcell::testing
