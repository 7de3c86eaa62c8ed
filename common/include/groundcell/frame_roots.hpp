// Which files perception may open: a playback request names a frames manifest, which names a cell
// file and frame files, and any participant can publish one. Perception reads only under the
// roots the cell (`frame_roots`), the mesh (`--frame-root`, --param frame_roots=a:b) and its run
// directory allow; a path is judged after its symbolic links are resolved, and before it is opened.
#pragma once

#include <optional>
#include <string>
#include <vector>

namespace groundcell {

class FrameRoots {
 public:
  /** `roots`: directories (made absolute and resolved here); empty entries are ignored. */
  explicit FrameRoots(const std::vector<std::string>& roots);
  /** Splits a --param value "a:b:c" into directories. */
  static std::vector<std::string> Split(const std::string& list);

  /** Why `path` may not be opened ("" when it may): it resolves outside every root. */
  std::optional<std::string> Refusal(const std::string& path) const;
  const std::vector<std::string>& roots() const { return roots_; }

 private:
  std::vector<std::string> roots_;
};

}  // namespace groundcell
