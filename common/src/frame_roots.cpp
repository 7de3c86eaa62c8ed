#include "groundcell/frame_roots.hpp"

#include <filesystem>
#include <system_error>

namespace groundcell {

namespace {

/** `path` absolute, with every symbolic link of its existing part resolved and `..` removed. */
std::filesystem::path Resolved(const std::string& path) {
  std::error_code ec;
  std::filesystem::path p = std::filesystem::weakly_canonical(std::filesystem::absolute(path, ec), ec);
  if (ec) return std::filesystem::absolute(path).lexically_normal();
  return p;
}

bool Within(const std::filesystem::path& p, const std::filesystem::path& root) {
  auto pi = p.begin();
  for (auto ri = root.begin(); ri != root.end(); ++ri, ++pi) {
    if (ri->empty()) continue;  // a trailing separator
    if (pi == p.end() || *pi != *ri) return false;
  }
  return true;
}

}  // namespace

FrameRoots::FrameRoots(const std::vector<std::string>& roots) {
  for (const std::string& r : roots) {
    if (!r.empty()) roots_.push_back(Resolved(r).string());
  }
}

std::vector<std::string> FrameRoots::Split(const std::string& list) {
  std::vector<std::string> out;
  size_t start = 0;
  while (start <= list.size()) {
    const size_t colon = list.find(':', start);
    const std::string part = list.substr(start, colon == std::string::npos ? std::string::npos : colon - start);
    if (!part.empty()) out.push_back(part);
    if (colon == std::string::npos) break;
    start = colon + 1;
  }
  return out;
}

std::optional<std::string> FrameRoots::Refusal(const std::string& path) const {
  if (path.empty()) return std::string("an empty path");
  const std::filesystem::path p = Resolved(path);
  for (const std::string& r : roots_) {
    if (Within(p, r)) return std::nullopt;
  }
  std::string list;
  for (const std::string& r : roots_) list += (list.empty() ? "" : ", ") + r;
  return path + (p.string() != path ? " (" + p.string() + ")" : "") + " is outside the frame roots (" +
         (list.empty() ? "none" : list) + ")";
}

}  // namespace groundcell
